#include "materials/image_texture.h"

#include <OpenImageIO/texture.h>

#include <stdexcept>

namespace orator::render {
namespace {

OIIO::TextureSystem& textureSystem() {
  // Shared and never destroyed: textures live as long as the process (OIIO's own advice for a
  // renderer's texture cache).
  static OIIO::TextureSystem* system = [] {
    OIIO::TextureSystem* s = OIIO::TextureSystem::create(true);
    s->attribute("max_memory_MB", 1024.0f);
    s->attribute("automip", 1);
    return s;
  }();
  return *system;
}

}  // namespace

ImageTexture::ImageTexture(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error))
    throw std::runtime_error(file.string() + ": texture not found");
  OIIO::TextureSystem& system = textureSystem();
  const OIIO::ustring name(file.string());
  auto* handle = system.get_texture_handle(name);
  int channels = 0;
  if (!handle || !system.get_texture_info(handle, nullptr, 0, OIIO::ustring("channels"), OIIO::TypeDesc::INT, &channels) ||
      channels < 1)
    throw std::runtime_error(file.string() + ": not a texture OpenImageIO can read: " + system.geterror());
  handle_ = handle;
  channels_ = channels;
}

ImageTexture::~ImageTexture() = default;

Color ImageTexture::lookup(const Vec2& uv, float width) const {
  OIIO::TextureSystem& system = textureSystem();
  // The thread's own tile-cache state, fetched once per thread rather than on every lookup
  // (OIIO's advice for renderers; it measured no faster here, 2026-12-25).
  thread_local OIIO::TextureSystem::Perthread* const thread_info = system.get_perthread_info();
  static const OIIO::TextureOpt options = [] {
    OIIO::TextureOpt o;
    o.swrap = OIIO::TextureOpt::WrapPeriodic;
    o.twrap = OIIO::TextureOpt::WrapClamp;
    // Bilinear within a MIP level, trilinear across: OIIO's default "smart bicubic" is a
    // B-spline that softens even the finest level (it does not pass through the texels).
    o.interpmode = OIIO::TextureOpt::InterpBilinear;
    o.mipmode = OIIO::TextureOpt::MipModeTrilinear;
    return o;
  }();
  OIIO::TextureOpt lookup_options = options;  // texture() takes it by non-const reference
  float rgb[3] = {0, 0, 0};
  const int channels = channels_ >= 3 ? 3 : 1;
  // OIIO's t runs down the image; ours runs up.
  system.texture(static_cast<OIIO::TextureSystem::TextureHandle*>(handle_), thread_info, lookup_options, uv.x(),
                 1 - uv.y(), width, 0, 0, width, channels, rgb);
  return channels == 3 ? Color(rgb[0], rgb[1], rgb[2]) : Color::Constant(rgb[0]);
}

}  // namespace orator::render
