#include "cli/outputs.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "cli/usage_error.hpp"

namespace mesen::app::cli {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

void check_writable_folder(const std::string& option, const std::string& path, const fs::path& folder) {
  std::error_code ec;
  if (!fs::exists(folder, ec))
    throw UsageError(fmt::format("{} '{}': folder '{}' does not exist (make it first)", option, path, folder.string()));
  if (!fs::is_directory(folder, ec))
    throw UsageError(fmt::format("{} '{}': '{}' is not a folder", option, path, folder.string()));
  // Writable is what a file made there says: access() lets root through on read-only trees such as
  // /sys and /proc, where the work would only fail at its end.
  std::string probe = (folder / ".mesen-write-check-XXXXXX").string();
  const int fd = mkstemp(probe.data());
  if (fd < 0)
    throw UsageError(fmt::format("{} '{}': folder '{}' is not writable ({})", option, path, folder.string(),
                                 std::strerror(errno)));
  close(fd);
  unlink(probe.c_str());
}

}  // namespace

void check_output_file(const std::string& option, const std::string& path,
                       std::initializer_list<const char*> extensions) {
  if (path.empty()) throw UsageError(fmt::format("{}: the file name is empty", option));
  const fs::path file(path);
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw UsageError(fmt::format("{} '{}': is a folder; name a file in it", option, path));
  if (extensions.size() > 0) {
    const std::string ext = lower(file.extension().string());
    if (std::none_of(extensions.begin(), extensions.end(), [&](const char* e) { return ext == e; })) {
      std::string wanted;
      for (const char* e : extensions) wanted += (wanted.empty() ? "" : " or ") + std::string("*") + e;
      throw UsageError(fmt::format("{} '{}': name it {} (the format written)", option, path, wanted));
    }
  }
  check_writable_folder(option, path, file.parent_path().empty() ? fs::path(".") : file.parent_path());
}

void prepare_output_dir(const std::string& option, const std::string& path) {
  if (path.empty()) throw UsageError(fmt::format("{}: the folder name is empty", option));
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw UsageError(fmt::format("{} '{}': a file of that name is in the way of the folder", option, path));
  fs::create_directories(path, ec);
  if (ec) throw UsageError(fmt::format("{} '{}': cannot make the folder ({})", option, path, ec.message()));
  check_writable_folder(option, path, path);
}

}  // namespace mesen::app::cli
