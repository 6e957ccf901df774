// §III-B rough alignment: rotation, translation and anisotropic scale recovered from matched
// points; the band stretch places the found bands exactly.
#include "remesh/rough_alignment.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <random>

using namespace orator::rig;

namespace {

RoughAlignment knownTransform() {
  RoughAlignment a;
  a.rotation =
      (Eigen::AngleAxisf(0.09f, Eigen::Vector3f::UnitY()) * Eigen::AngleAxisf(-0.05f, Eigen::Vector3f::UnitX()) *
       Eigen::AngleAxisf(0.04f, Eigen::Vector3f::UnitZ()))
          .toRotationMatrix();
  a.scale = {1.04f, 0.97f, 1.02f};
  a.translation = {0.6f, -0.8f, 0.4f};
  return a;
}

std::vector<Eigen::Vector3f> headPoints() {
  std::mt19937 random(5);
  std::uniform_real_distribution<float> angle(-3.1f, 3.1f), height(-12, 10);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 40; ++i) {
    const float t = angle(random);
    points.push_back({8 * std::sin(t), height(random), 9 * std::cos(t)});
  }
  return points;
}

}  // namespace

TEST_CASE("the global fit recovers rotation, translation and anisotropic scale from exact matches") {
  const RoughAlignment truth = knownTransform();
  std::vector<PointMatch> matches;
  for (const Eigen::Vector3f& p : headPoints()) matches.push_back({p, truth.apply(p), 1});
  const RoughAlignment fit = fitGlobalTransform(matches, RoughAlignment{});
  CHECK((fit.rotation - truth.rotation).norm() < 1e-3f);
  CHECK((fit.scale - truth.scale).norm() < 1e-3f);
  CHECK((fit.translation - truth.translation).norm() < 1e-3f);
  for (const PointMatch& m : matches) CHECK((fit.apply(m.templatePoint) - m.scanPoint).norm() < 1e-3f);
  CHECK((fit.toTemplateFrame(fit.apply(Eigen::Vector3f(1, 2, 3))) - Eigen::Vector3f(1, 2, 3)).norm() < 1e-4f);
}

TEST_CASE("weights decide between matches that disagree") {
  std::vector<PointMatch> matches;
  for (const Eigen::Vector3f& p : headPoints()) matches.push_back({p, p + Eigen::Vector3f(1, 0, 0), 1});
  for (const Eigen::Vector3f& p : headPoints()) matches.push_back({p, p + Eigen::Vector3f(-1, 0, 0), 1e-4f});
  CHECK(fitGlobalTransform(matches, RoughAlignment{}).translation.x() == Approx(1).margin(1e-2));
}

TEST_CASE("too few matches are refused") {
  CHECK_THROWS_AS(fitGlobalTransform({{}, {}}, RoughAlignment{}), std::invalid_argument);
}

TEST_CASE("the rough alignment maps the template's bands onto the scan's, with the global pose") {
  const RoughAlignment pose = knownTransform();
  const FaceBands templateBands{11.4f, 2.2f, 0.f, -4.7f, -9.7f};
  // A person whose face is longer between the eyes and the nose base, shorter to the chin.
  RoughAlignment truth = pose;
  truth.stretch = VerticalStretch(templateBands, {11.5f, 2.3f, 0.f, -5.1f, -9.6f});
  std::vector<PointMatch> matches;
  for (const Eigen::Vector3f& p : headPoints()) matches.push_back({p, truth.apply(p), 1});
  const auto onMidline = [&](float y) { return truth.apply(Eigen::Vector3f(0, y, 9)); };
  const BandFeatures found{std::nullopt, onMidline(templateBands.brows), onMidline(templateBands.eyes),
                           onMidline(templateBands.noseBase), onMidline(templateBands.chin)};
  const RoughAlignment fit = fitRoughAlignment(matches, templateBands, found);
  for (float y : {templateBands.brows, templateBands.eyes, templateBands.noseBase, templateBands.chin})
    CHECK((fit.apply(Eigen::Vector3f(0, y, 9)) - onMidline(y)).norm() < 2e-3f);
  CHECK(fit.stretch.stretch(2) > 1.05f);
  CHECK(fit.stretch.stretch(3) < 0.95f);
  CHECK((fit.rotation - pose.rotation).norm() < 1e-2f);
}
