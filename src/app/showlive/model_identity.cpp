#include "showlive/model_identity.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "mesen/net/codec.hpp"

namespace mesen::app {

net::ModelInfo model_info(uint8_t seat, const std::string& path) {
  net::ModelInfo info;
  info.seat = seat;
  std::string name = std::filesystem::path(path).filename().string();
  if (name.size() > net::kMaxNameBytes) name.resize(net::kMaxNameBytes);
  for (char& c : name)
    if (c < 0x20 || c > 0x7e) c = '?';
  info.name = name.empty() ? "?" : name;
  std::ifstream file(path, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.good() || file.eof()) info.hash = net::content_hash(bytes);
  return info;
}

std::vector<net::ModelInfo> show_model_infos(const std::string& set_path, const std::vector<std::string>& avatar_paths) {
  std::vector<net::ModelInfo> infos = {model_info(net::kSetModel, set_path)};
  for (size_t k = 0; k < avatar_paths.size() && k < size_t(net::kMaxSeats); ++k) infos.push_back(model_info(uint8_t(k), avatar_paths[k]));
  return infos;
}

std::vector<std::string> model_differences(const std::optional<net::ModelInfo>& studio_set,
                                           const std::vector<std::optional<net::ModelInfo>>& studio_seats,
                                           const std::vector<net::ModelInfo>& ours) {
  std::vector<std::string> lines;
  const auto compare = [&](const std::string& what, const std::optional<net::ModelInfo>& theirs, const net::ModelInfo* mine) {
    if (theirs && mine && theirs->hash == mine->hash) return;
    if (theirs && mine) {
      lines.push_back(fmt::format("{}: the studio draws '{}', this participant '{}'{}", what, theirs->name, mine->name,
                                  theirs->name == mine->name ? " (another file of that name)" : ""));
    } else if (theirs) {
      lines.push_back(fmt::format("{}: the studio draws '{}', this participant nothing", what, theirs->name));
    } else if (mine) {
      lines.push_back(fmt::format("{}: this participant draws '{}', the studio nothing", what, mine->name));
    }
  };
  const net::ModelInfo* my_set = nullptr;
  std::vector<const net::ModelInfo*> my_seats(std::max(studio_seats.size(), ours.size()), nullptr);
  for (const net::ModelInfo& m : ours) {
    if (m.seat == net::kSetModel) my_set = &m;
    else if (m.seat < my_seats.size()) my_seats[m.seat] = &m;
  }
  compare("the set", studio_set, my_set);
  for (size_t k = 0; k < my_seats.size(); ++k)
    compare(fmt::format("seat {}'s avatar", char('a' + k)), k < studio_seats.size() ? studio_seats[k] : std::nullopt, my_seats[k]);
  return lines;
}

}  // namespace mesen::app
