// Which files a show draws, as the session says it (net::ModelInfo): the set's and each seat's
// avatar's file name and a hash of its bytes. The studio tells each participant its own; the
// participant compares them with what it loaded and says where they differ, since files do not
// cross the network and a participant with another avatar for a seat draws that one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mesen/net/messages.hpp"

namespace mesen::app {

// The file's name (without folders; a byte that is not printable ASCII as '?', at most 32) and
// the hash of its bytes; a file that cannot be read hashes as nothing (and so matches nothing).
net::ModelInfo model_info(uint8_t seat, const std::string& path);

// The show's files: the set's, then each avatar's.
std::vector<net::ModelInfo> show_model_infos(const std::string& set_path, const std::vector<std::string>& avatar_paths);

// One line per file that differs between the studio's and ours ("seat b's avatar: the studio
// draws 'bob.vrm', this participant 'guest.vrm'"), none when all match. A seat the studio told of
// but this participant has no avatar for, or the other way round, is said too.
std::vector<std::string> model_differences(const std::optional<net::ModelInfo>& studio_set,
                                           const std::vector<std::optional<net::ModelInfo>>& studio_seats,
                                           const std::vector<net::ModelInfo>& ours);

}  // namespace mesen::app
