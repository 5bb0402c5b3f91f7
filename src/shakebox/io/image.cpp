// Image files through stb_image / stb_image_write. libstb already holds the implementations,
// so neither STB_IMAGE_IMPLEMENTATION nor STB_IMAGE_WRITE_IMPLEMENTATION is defined here.
#include "shakebox/io/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "shakebox/io/atomic_file.hpp"

namespace shakebox::io {
namespace {

// ITU-R BT.601 luma weights (as Matlab's rgb2gray).
constexpr float kRed = 0.298936f, kGreen = 0.587043f, kBlue = 0.114021f;

struct StbFree {
  void operator()(void* p) const noexcept { stbi_image_free(p); }
};

template <typename Sample>
GreyImage to_grey(const Sample* data, int width, int height, int channels, float full_scale) {
  GreyImage image(width, height);
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const auto c = static_cast<std::size_t>(channels);
  for (std::size_t i = 0; i < n; ++i) {
    const Sample* px = data + i * c;
    const float v = channels >= 3 ? kRed * px[0] + kGreen * px[1] + kBlue * px[2]
                                  : static_cast<float>(px[0]);
    image.value[i] = v / full_scale;
  }
  return image;
}

}  // namespace

bool is_image_file(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  static constexpr std::array<const char*, 7> kKnown{".png", ".bmp", ".jpg", ".jpeg",
                                                     ".tga", ".pgm", ".ppm"};
  return std::find(kKnown.begin(), kKnown.end(), ext) != kKnown.end();
}

GreyImage read_grey_image(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw ImageError(file, "no such image file");
  const std::string name = file.string();
  int width = 0, height = 0, channels = 0;
  if (stbi_is_16_bit(name.c_str())) {
    std::unique_ptr<stbi_us, StbFree> data(stbi_load_16(name.c_str(), &width, &height, &channels, 0));
    if (!data) throw ImageError(file, std::string("cannot decode image: ") + stbi_failure_reason());
    return to_grey(data.get(), width, height, channels, 65535.0f);
  }
  std::unique_ptr<stbi_uc, StbFree> data(stbi_load(name.c_str(), &width, &height, &channels, 0));
  if (!data) throw ImageError(file, std::string("cannot decode image: ") + stbi_failure_reason());
  return to_grey(data.get(), width, height, channels, 255.0f);
}

void write_grey_png(const std::filesystem::path& file, const GreyImage& image) {
  if (image.width <= 0 || image.height <= 0) throw ImageError(file, "empty image, nothing to write");
  std::vector<std::uint8_t> bytes(image.value.size());
  std::transform(image.value.begin(), image.value.end(), bytes.begin(), [](float v) {
    const float c = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
    return static_cast<std::uint8_t>(std::lround(c * 255.0f));
  });
  write_atomic(file, [&](const std::filesystem::path& temporary) {
    if (stbi_write_png(temporary.string().c_str(), image.width, image.height, 1, bytes.data(),
                       image.width) == 0)
      throw ImageError(file, "cannot write PNG");
  });
}

}  // namespace shakebox::io
