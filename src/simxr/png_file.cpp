#include "png_file.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace mesen::simxr {
namespace {

// libpng reports errors by longjmp; the message is kept for the caller.
void on_png_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<std::string*>(png_get_error_ptr(png));
  *error = message;
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

// Captured frames are large (3024×1680 for two Vive eyes) and written inside xrEndFrame: the
// fastest deflate level and the Sub filter keep that to tens of milliseconds, not hundreds, at
// a file about a third larger than the default's.
// What the rows hold: RGBA 8 bits a channel, or one 16-bit grey channel (host order).
struct PixelLayout {
  int colour_type = PNG_COLOR_TYPE_RGBA;
  int bit_depth = 8;
  size_t row_bytes = 0;
};

bool encode(FILE* file, uint32_t width, uint32_t height, const uint8_t* pixels, const PixelLayout& layout,
            std::string& error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  if (png == nullptr) {
    error = "out of memory";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png)) != 0) {
    if (error.empty()) error = "out of memory";
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, layout.bit_depth, layout.colour_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_write_info(png, info);
  if (layout.bit_depth == 16) png_set_swap(png);  // PNG stores 16-bit samples big-endian; ours are little
  for (uint32_t y = 0; y < height; ++y) png_write_row(png, pixels + size_t{y} * layout.row_bytes);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Encodes to path + ".partial", then renames it into place.
bool write_png(const std::string& path, uint32_t width, uint32_t height, const uint8_t* pixels,
               const PixelLayout& layout, std::string& error) {
  const std::string partial = path + ".partial";
  FILE* file = std::fopen(partial.c_str(), "wb");
  if (file == nullptr) {
    error = partial + ": " + std::strerror(errno);
    return false;
  }
  std::string png_error;
  const bool encoded = encode(file, width, height, pixels, layout, png_error);
  const bool closed = std::fclose(file) == 0;
  if (!encoded || !closed) {
    error = partial + ": " + (encoded ? std::string(std::strerror(errno)) : png_error);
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

}  // namespace

bool write_png_rgba(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba,
                    std::string& error) {
  if (rgba.size() != static_cast<size_t>(width) * height * 4) {
    error = path + ": pixel buffer does not match the image size";
    return false;
  }
  return write_png(path, width, height, rgba.data(), {PNG_COLOR_TYPE_RGBA, 8, size_t{width} * 4}, error);
}

bool write_png_grey16(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint16_t>& grey,
                      std::string& error) {
  if (grey.size() != static_cast<size_t>(width) * height) {
    error = path + ": pixel buffer does not match the image size";
    return false;
  }
  return write_png(path, width, height, reinterpret_cast<const uint8_t*>(grey.data()),
                   {PNG_COLOR_TYPE_GRAY, 16, size_t{width} * 2}, error);
}

}  // namespace mesen::simxr
