// Atomic file output: everything shakebox writes goes to a temporary file beside the
// target and is renamed onto it only when complete, so a killed run never leaves a
// truncated snapshot, figure or summary behind.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace shakebox::io {

// Calls write(temporary) and renames the temporary onto path; removes it if write throws.
void write_atomic(const std::filesystem::path& path,
                  const std::function<void(const std::filesystem::path& temporary)>& write);
void write_text_atomic(const std::filesystem::path& path, std::string_view content);
[[nodiscard]] std::string read_text(const std::filesystem::path& path);

}  // namespace shakebox::io
