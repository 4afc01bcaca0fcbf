// Recorded motion: a CSV trace of device poses (`t_s,device,px,py,pz,qx,qy,qz,qw`, one header
// line, any devices interleaved), read into keyframes per device. Pure apart from reading the file.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "motion.hpp"

namespace mesen::simxr {

struct PoseTrace {
  std::map<std::string, std::vector<Keyframe>, std::less<>> by_device;  // times strictly increasing
};

// The trace in text, named path in messages; the device column may hold only the known names.
// On a bad header or row, nullopt and an error
// "path:line: what is wrong". Orientations must be unit quaternions (|q| within 1e-3 of 1; they
// are normalised), times finite and strictly increasing per device; blank lines and lines
// starting with '#' are skipped.
std::optional<PoseTrace> parse_pose_trace(std::string_view text, const std::string& path, const std::vector<std::string>& known,
                                          std::string& error);
// The same from a file.
std::optional<PoseTrace> read_pose_trace(const std::string& path, const std::vector<std::string>& known,
                                         std::string& error);

}  // namespace mesen::simxr
