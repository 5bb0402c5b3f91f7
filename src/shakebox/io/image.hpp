// Greyscale images for the camera pipeline (thesis 2.2.2: frames are "converted into
// grayscale"): PNG, BMP, JPEG, TGA, ... are decoded by stb_image (Debian libstb), colour is
// reduced to luminance with the ITU-R BT.601 weights that Matlab's rgb2gray uses, and values
// are scaled to [0, 1]. PNGs are written by stb_image_write, atomically.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace shakebox::io {

// Row-major grey values in [0, 1] (beyond after arithmetic); row 0 is the top of the image.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<float> value;  // width * height entries

  GreyImage() = default;
  GreyImage(int w, int h, float fill = 0.0f)
      : width(w), height(h), value(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}
  [[nodiscard]] float& at(int x, int y) noexcept {
    return value[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(x)];
  }
  [[nodiscard]] float at(int x, int y) const noexcept {
    return value[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(x)];
  }
};

// An image that is missing, unreadable or not of the expected size; names the file.
class ImageError : public std::runtime_error {
 public:
  ImageError(const std::filesystem::path& file, const std::string& what)
      : std::runtime_error(file.string() + ": " + what), file_(file) {}
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

 private:
  std::filesystem::path file_;
};

// True for the extensions of formats stb_image decodes: png, bmp, jpg, jpeg, tga, pgm, ppm
// (case-insensitive). TIFF is not among them: stb_image has no TIFF decoder.
[[nodiscard]] bool is_image_file(const std::filesystem::path& file);

// 8- and 16-bit images, any channel count (alpha is ignored). Throws ImageError.
[[nodiscard]] GreyImage read_grey_image(const std::filesystem::path& file);

// 8-bit greyscale PNG; values are clamped to [0, 1] and rounded to 0..255.
void write_grey_png(const std::filesystem::path& file, const GreyImage& image);

}  // namespace shakebox::io
