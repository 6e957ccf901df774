#pragma once
// An image texture read through OpenImageIO's TextureSystem: MIP-mapped, filtered and tiled, its
// tiles cached across threads (one TextureSystem for the process, 1 GiB of tiles). Make tiled,
// MIP-mapped files with `maketx` or ImageBufAlgo::make_texture; a plain image works too, at the
// cost of converting it on first use.
//
// Texture coordinates are OBJ's and USD's: (0, 0) the image's bottom-left corner, u to the
// right, v up; lookups wrap periodically in u and clamp in v.
#include <filesystem>
#include <memory>

#include "description/scene_description.h"

namespace orator::render {

class ImageTexture {
 public:
  // Throws std::runtime_error naming the file if it is missing or is not an image OpenImageIO
  // reads.
  explicit ImageTexture(const std::filesystem::path& file);
  ~ImageTexture();
  ImageTexture(const ImageTexture&) = delete;
  ImageTexture& operator=(const ImageTexture&) = delete;

  // The filtered colour over a footprint `width` wide in texture space (0: the finest level);
  // a one-channel image gives its value in all three.
  Color lookup(const Vec2& uv, float width = 0) const;

 private:
  void* handle_;  // OIIO::TextureSystem::TextureHandle, opaque here
  int channels_;
};

}  // namespace orator::render
