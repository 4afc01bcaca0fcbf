#include "png_file.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace mesen::simxr {

bool write_png_rgba(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba,
                    std::string& error) {
  if (rgba.size() != static_cast<size_t>(width) * height * 4) {
    error = path + ": pixel buffer does not match the image size";
    return false;
  }
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = width;
  image.height = height;
  image.format = PNG_FORMAT_RGBA;
  const std::string partial = path + ".partial";
  if (png_image_write_to_file(&image, partial.c_str(), 0, rgba.data(), 0, nullptr) == 0) {
    error = partial + ": " + image.message;
    png_image_free(&image);
    std::remove(partial.c_str());
    return false;
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    error = path + ": " + std::strerror(errno);
    std::remove(partial.c_str());
    return false;
  }
  return true;
}

}  // namespace mesen::simxr
