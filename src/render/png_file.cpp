// PNG in and out through libpng's simplified API (png.h, "Simplified API").
#include "mesen/render/png_file.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace mesen::render {

void write_png(const std::string& path, const RgbaImage& image) {
  if (image.rgba.size() != size_t(image.width_px) * image.height_px * 4)
    throw std::runtime_error(path + ": the pixel buffer does not match the image size " +
                             std::to_string(image.width_px) + "x" + std::to_string(image.height_px));
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = image.width_px;
  png.height = image.height_px;
  png.format = PNG_FORMAT_RGBA;
  const std::string partial = path + ".partial";
  if (png_image_write_to_file(&png, partial.c_str(), 0, image.rgba.data(), 0, nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    std::remove(partial.c_str());
    throw std::runtime_error(partial + ": " + message);
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    const std::string message = std::strerror(errno);
    std::remove(partial.c_str());
    throw std::runtime_error(path + ": " + message);
  }
}

RgbaImage read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0)
    throw std::runtime_error(path + ": " + png.message);
  png.format = PNG_FORMAT_RGBA;
  RgbaImage image;
  image.width_px = png.width;
  image.height_px = png.height;
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error(path + ": " + message);
  }
  return image;
}

}  // namespace mesen::render
