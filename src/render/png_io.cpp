// PNG read / write with libpng (setjmp error handling kept inside this file).
#include "mobmanip/render/png_io.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace mobmanip::render {
namespace {

// libpng reports errors through longjmp; the message is kept here for the caller.
struct PngError {
  char text[256] = {};
};

void on_error(png_structp png, png_const_charp message) {
  auto* e = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(e->text, sizeof e->text, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

struct File {
  std::FILE* f = nullptr;
  ~File() {
    if (f != nullptr) std::fclose(f);
  }
};

}  // namespace

RenderStatus write_png(const std::string& path, int width, int height, const std::uint8_t* rgb, int compression,
                       std::string* error) {
  if (width <= 0 || height <= 0 || rgb == nullptr) {
    if (error != nullptr) *error = path + ": empty image";
    return RenderStatus::kBadInput;
  }
  File file;
  file.f = std::fopen(path.c_str(), "wb");
  if (file.f == nullptr) {
    if (error != nullptr) *error = path + ": cannot open for writing: " + std::strerror(errno);
    return RenderStatus::kIoError;
  }
  PngError e;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &e, on_error, on_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    if (error != nullptr) *error = path + ": libpng could not start";
    return RenderStatus::kIoError;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    if (error != nullptr) *error = path + ": libpng: " + e.text;
    return RenderStatus::kIoError;
  }
  png_init_io(png, file.f);
  png_set_compression_level(png, compression < 0 ? 1 : (compression > 9 ? 9 : compression));
  // cheap filtering: frame sequences favour speed over size
  png_set_filter(png, PNG_FILTER_TYPE_BASE, compression <= 2 ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t row = static_cast<std::size_t>(width) * 3u;
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(rgb + static_cast<std::size_t>(y) * row));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.f) != 0) {
    if (error != nullptr) *error = path + ": write failed: " + std::strerror(errno);
    return RenderStatus::kIoError;
  }
  return RenderStatus::kOk;
}

RenderStatus read_png(const std::string& path, int* width, int* height, std::vector<std::uint8_t>* rgb,
                      std::string* error) {
  File file;
  file.f = std::fopen(path.c_str(), "rb");
  if (file.f == nullptr) {
    if (error != nullptr) *error = path + ": cannot open: " + std::strerror(errno);
    return RenderStatus::kIoError;
  }
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, file.f) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    if (error != nullptr) *error = path + ": not a PNG file";
    return RenderStatus::kIoError;
  }
  PngError e;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &e, on_error, on_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    if (error != nullptr) *error = path + ": libpng could not start";
    return RenderStatus::kIoError;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    if (error != nullptr) *error = path + ": libpng: " + e.text;
    return RenderStatus::kIoError;
  }
  png_init_io(png, file.f);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  // normalise every colour type and depth to 8-bit RGB
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  const auto w = static_cast<int>(png_get_image_width(png, info));
  const auto h = static_cast<int>(png_get_image_height(png, info));
  const std::size_t row = png_get_rowbytes(png, info);
  rgb->assign(row * static_cast<std::size_t>(h), 0);
  for (int y = 0; y < h; ++y) png_read_row(png, rgb->data() + static_cast<std::size_t>(y) * row, nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  *width = w;
  *height = h;
  return RenderStatus::kOk;
}

}  // namespace mobmanip::render
