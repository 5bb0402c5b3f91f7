// Listing and natural ordering of camera frames.
#include "shakebox/analysis/image_frames.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "shakebox/core/input_error.hpp"
#include "shakebox/io/image.hpp"

namespace shakebox::analysis {
namespace {

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

}  // namespace

bool natural_less(std::string_view a, std::string_view b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (is_digit(a[i]) && is_digit(b[j])) {
      // Compare the digit runs as numbers: skip leading zeros, then longer is larger.
      std::size_t ia = i, jb = j;
      while (ia < a.size() && a[ia] == '0') ++ia;
      while (jb < b.size() && b[jb] == '0') ++jb;
      std::size_t ea = ia, eb = jb;
      while (ea < a.size() && is_digit(a[ea])) ++ea;
      while (eb < b.size() && is_digit(b[eb])) ++eb;
      if (ea - ia != eb - jb) return ea - ia < eb - jb;
      const int c = a.substr(ia, ea - ia).compare(b.substr(jb, eb - jb));
      if (c != 0) return c < 0;
      // Equal numbers: fewer leading zeros first, so the order is still total.
      if (ia - i != jb - j) return ia - i < jb - j;
      i = ea;
      j = eb;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::vector<std::filesystem::path> list_frames(const std::filesystem::path& folder, std::string_view what) {
  const std::string name = std::string(what) + " " + folder.string();
  std::error_code ec;
  if (!std::filesystem::exists(folder, ec)) throw core::InputError(name + ": no such folder");
  if (!std::filesystem::is_directory(folder, ec)) throw core::InputError(name + ": not a folder");
  std::vector<std::filesystem::path> frames;
  std::filesystem::directory_iterator it(folder, ec);
  if (ec) throw core::InputError(name + ": cannot list the folder: " + ec.message());
  for (const auto& entry : it) {
    const std::string file = entry.path().filename().string();
    if (file.empty() || file.front() == '.') continue;
    if (!entry.is_regular_file(ec) || !io::is_image_file(entry.path())) continue;
    frames.push_back(entry.path());
  }
  if (frames.empty())
    throw core::InputError(name + ": empty, no PNG, BMP, JPEG, TGA or PGM/PPM images in it");
  std::sort(frames.begin(), frames.end(), [](const auto& a, const auto& b) {
    return natural_less(a.filename().string(), b.filename().string());
  });
  return frames;
}

}  // namespace shakebox::analysis
