// What the studio and the participant are told on their command lines about the network: a
// HOST:PORT, a show's name, a secret kept in a file. Each refused by name when it cannot work.
#pragma once

#include <cstdint>
#include <string>

#include "mesen/net/impairment.hpp"

namespace mesen::app {

struct HostPort {
  std::string host;
  uint16_t port = 0;
};
// "127.0.0.1:7480", "studio.local:7480", "*:7480"; port 0 (the system picks one) only where
// any_port. Throws cli::UsageError naming the option.
HostPort parse_host_port(const std::string& option, const std::string& text, bool any_port = false);
// 1 to 32 printable characters; throws cli::UsageError.
std::string check_show_name(const std::string& option, const std::string& name);
// The first line of the file, at least 16 characters; throws cli::UsageError naming the file.
std::string read_secret_file(const std::string& path);
// --net-impair's text (net::parse_impairment); throws cli::UsageError saying what is wrong.
net::ImpairmentSpec parse_impairment_option(const std::string& text);

}  // namespace mesen::app
