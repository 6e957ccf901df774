#include "visemes/viseme_statistics.h"

#include <stdexcept>

namespace orator::rig {

std::vector<VisemeInstance> visemeInstances(const PersonCapture& capture) {
  std::vector<VisemeInstance> instances;
  size_t offset = 0;
  for (const CaptureTake& take : capture.takes) {
    const std::vector<CaptureFrame>& frames = take.frames;
    for (size_t start = 0; start < frames.size();) {
      size_t end = start + 1;
      if (!frames[start].viseme) {
        start = end;
        continue;
      }
      while (end < frames.size() && frames[end].viseme == frames[start].viseme) ++end;
      instances.push_back({*frames[start].viseme, offset + start + (end - start - 1) / 2});
      start = end;
    }
    offset += frames.size();
  }
  return instances;
}

PersonVisemes visemeStatistics(const PersonCapture& capture, const Eigen::MatrixXd& coordinates) {
  if (size_t(coordinates.cols()) != capture.frameCount())
    throw std::invalid_argument("visemeStatistics: capture " + capture.name + " has " +
                                std::to_string(capture.frameCount()) + " frames but " +
                                std::to_string(coordinates.cols()) + " coordinate columns");
  const Eigen::Index k = coordinates.rows();
  std::array<std::vector<size_t>, speech::kVisemeCount> frames;
  for (const VisemeInstance& instance : visemeInstances(capture))
    frames[size_t(instance.viseme)].push_back(instance.frame);

  PersonVisemes result;
  result.name = capture.name;
  result.person = capture.person;
  for (int v = 0; v < speech::kVisemeCount; ++v) {
    const std::vector<size_t>& at = frames[size_t(v)];
    if (at.empty())
      throw std::invalid_argument("visemeStatistics: capture " + capture.name + " has no instance of viseme " +
                                  std::string(speech::visemeName(speech::Viseme(v))) +
                                  ", so its point in Viseme Space is unknown");
    Eigen::MatrixXd points(k, Eigen::Index(at.size()));
    for (size_t i = 0; i < at.size(); ++i) points.col(Eigen::Index(i)) = coordinates.col(Eigen::Index(at[i]));
    VisemePoint& point = result.visemes[size_t(v)];
    point.mean = points.rowwise().mean();
    point.covariance = Eigen::MatrixXd::Zero(k, k);
    if (at.size() > 1) {
      const Eigen::MatrixXd centred = points.colwise() - point.mean;
      point.covariance = centred * centred.transpose() / double(at.size() - 1);
    }
    result.instances[size_t(v)] = int(at.size());
  }
  return result;
}

}  // namespace orator::rig
