#pragma once
/// \file
/// \brief PNG files of 8-bit RGB images (libpng).

#include <cstdint>
#include <string>
#include <vector>

#include "mobmanip/render/status.hpp"

namespace mobmanip::render {

/// \brief Writes width x height packed RGB8 pixels (top row first) as a PNG.
/// \param[in] compression zlib level 0..9 (1: fast, what frame sequences want).
/// \param[out] error The file and libpng's reason on failure.
RenderStatus write_png(const std::string& path, int width, int height, const std::uint8_t* rgb, int compression,
                       std::string* error);

/// \brief Reads a PNG into packed RGB8 (grey, palette, 16-bit and alpha are converted; alpha dropped).
RenderStatus read_png(const std::string& path, int* width, int* height, std::vector<std::uint8_t>* rgb,
                      std::string* error);

}  // namespace mobmanip::render
