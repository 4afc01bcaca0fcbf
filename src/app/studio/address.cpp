#include "studio/address.hpp"

#include <fstream>

#include <fmt/format.h>

#include "cli/usage_error.hpp"
#include "mesen/net/messages.hpp"

namespace mesen::app {

HostPort parse_host_port(const std::string& option, const std::string& text, bool any_port) {
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    throw cli::UsageError(fmt::format("{} '{}': expected HOST:PORT, as 127.0.0.1:7480", option, text));
  const std::string port = text.substr(colon + 1);
  if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5 || std::stoi(port) > 65535 ||
      (std::stoi(port) == 0 && !any_port))
    throw cli::UsageError(fmt::format("{} '{}': the port '{}' is not a number from {} to 65535", option, text, port,
                                      any_port ? 0 : 1));
  return {text.substr(0, colon), uint16_t(std::stoi(port))};
}

std::string check_show_name(const std::string& option, const std::string& name) {
  bool printable = !name.empty() && name.size() <= net::kMaxNameBytes;
  for (const char c : name) printable = printable && c >= 0x20 && c <= 0x7e;
  if (!printable) throw cli::UsageError(fmt::format("{} '{}': a name is 1 to {} printable characters", option, name, net::kMaxNameBytes));
  return name;
}

std::string read_secret_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw cli::UsageError(fmt::format("--secret-file '{}': cannot read it", path));
  std::string line;
  std::getline(in, line);
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  if (line.size() < 16)
    throw cli::UsageError(fmt::format("--secret-file '{}': the passphrase on its first line is {} characters; use 16 or more "
                                      "(a long random one: the studio's only lock)",
                                      path, line.size()));
  return line;
}

net::ImpairmentSpec parse_impairment_option(const std::string& text) {
  std::string error;
  const std::optional<net::ImpairmentSpec> spec = net::parse_impairment(text, error);
  if (!spec) throw cli::UsageError(fmt::format("--net-impair '{}': {}", text, error));
  return *spec;
}

}  // namespace mesen::app
