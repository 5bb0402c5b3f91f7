// The frames of a camera run (thesis 2.2.2: one bitmap per trigger of the shaker, so the
// file order is the time order): every PNG, BMP, JPEG, TGA or PGM/PPM in a folder, sorted
// naturally, so that frame_9.png comes before frame_10.png whatever the zero padding.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace shakebox::analysis {

// True if a sorts before b in natural order: digit runs compare as numbers, the rest as text.
[[nodiscard]] bool natural_less(std::string_view a, std::string_view b);

// The image files directly inside folder (not in subfolders; hidden files skipped), in
// natural order of their names. what names the folder in errors ("FRAMES_DIR", "--background").
// Throws core::InputError if the folder is missing or holds no image.
[[nodiscard]] std::vector<std::filesystem::path> list_frames(const std::filesystem::path& folder,
                                                             std::string_view what);

}  // namespace shakebox::analysis
