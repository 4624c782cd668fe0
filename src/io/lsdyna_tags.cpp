#include "io/lsdyna_tags.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <sstream>
#include <stdexcept>

namespace dermadyn::io {

std::vector<std::string> tag_lines(std::string_view name, std::string_view kind,
                                   std::span<const double> values) {
  std::vector<std::string> lines{fmt::format(" {}: {}", name, kind)};
  for (std::size_t i = 0; i < values.size(); i += 3) {
    std::string line = fmt::format(" {}+", name);
    for (std::size_t k = i; k < std::min(i + 3, values.size()); ++k) {
      line += fmt::format(" {:.17g}", values[k]);
    }
    lines.push_back(line);
  }
  return lines;
}

std::optional<CommentTag> read_tag(std::span<const std::string_view> comments,
                                   std::string_view name) {
  const std::string head = fmt::format("{}:", name);
  const std::string more = fmt::format("{}+", name);
  std::optional<CommentTag> tag;
  std::string numbers;
  for (const std::string_view c : comments) {
    if (const std::size_t at = c.find(head); at != std::string_view::npos) {
      std::string_view kind = c.substr(at + head.size());
      kind.remove_prefix(std::min(kind.find_first_not_of(' '), kind.size()));
      kind = kind.substr(0, kind.find_last_not_of(' ') + 1);
      tag.emplace();
      tag->kind = kind;
    } else if (const std::size_t m = c.find(more); m != std::string_view::npos) {
      numbers.append(" ").append(c.substr(m + more.size()));
    }
  }
  if (!tag) {
    return tag;
  }
  std::istringstream in(numbers);
  for (double x = 0.0; in >> x;) {
    tag->values.push_back(x);
  }
  if (!in.eof()) {
    throw std::invalid_argument(
        fmt::format("expected the numbers of a {} tag, found '{}'", name, numbers));
  }
  return tag;
}

} // namespace dermadyn::io
