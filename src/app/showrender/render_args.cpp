// Parsing `mesen render`'s list and size arguments.
#include "render_args.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "cli/usage_error.hpp"

namespace mesen::app {
namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

}  // namespace

std::vector<std::pair<std::string, float>> parse_expression_list(const std::string& text) {
  std::vector<std::pair<std::string, float>> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = trim(text.substr(start, comma - start));
    start = comma + 1;
    const std::string where = "--expression '" + text + "': ";
    const size_t eq = item.find('=');
    if (item.empty() || eq == std::string::npos || eq == 0)
      throw cli::UsageError(where + "'" + item + "' is not name=weight (as in aa=0.8,blink=1)");
    const std::string name = trim(item.substr(0, eq));
    const std::string number = trim(item.substr(eq + 1));
    float weight = 0.0f;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), weight);
    if (error != std::errc() || end != number.data() + number.size() || number.empty() || !std::isfinite(weight))
      throw cli::UsageError(where + "weight '" + number + "' of " + name + " is not a number");
    if (weight < 0.0f || weight > 1.0f)
      throw cli::UsageError(where + "weight " + number + " of " + name + " is outside 0…1");
    for (const auto& [seen, w] : out)
      if (seen == name) throw cli::UsageError(where + name + " is given twice");
    out.emplace_back(name, weight);
  }
  return out;
}

PictureSize parse_picture_size(const std::string& text, const std::string& option) {
  const std::string where = option + " '" + text + "': ";
  const size_t x = text.find('x');
  auto side = [&](const std::string& part, const char* what) {
    uint32_t v = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || error != std::errc() || end != part.data() + part.size())
      throw cli::UsageError(where + "expected WIDTHxHEIGHT in pixels, as in 1280x720");
    if (v == 0 || v > max_picture_side_px)
      throw cli::UsageError(where + "the " + what + " must be 1…" + std::to_string(max_picture_side_px) + " px");
    return v;
  };
  if (x == std::string::npos) throw cli::UsageError(where + "expected WIDTHxHEIGHT in pixels, as in 1280x720");
  return {side(text.substr(0, x), "width"), side(text.substr(x + 1), "height")};
}

}  // namespace mesen::app
