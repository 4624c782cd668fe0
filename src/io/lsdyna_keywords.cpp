#include "io/lsdyna_keywords.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace dermadyn::io {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::string upper(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return out;
}

std::string shown(std::string_view s) {
  return fmt::format("'{}'", s.substr(0, 80));
}

class KeywordReader {
public:
  DeckText read(const std::filesystem::path& path) {
    read_file(path, 0, true);
    return std::move(deck_);
  }

private:
  void read_file(const std::filesystem::path& path, int depth, bool main) {
    const std::string name = path.string();
    if (depth > 20) {
      throw InputError(name, 0, "*INCLUDE", "at most 20 nested includes", "an include loop");
    }
    std::error_code ec;
    std::ifstream in(path, std::ios::binary);
    if (!in || !std::filesystem::is_regular_file(path, ec)) { // not a directory, a device, a pipe
      throw InputError(name, 0, "", "a readable LS-DYNA keyword file", "none");
    }
    std::ostringstream text;
    text << in.rdbuf();
    const int file = static_cast<int>(deck_.files.size());
    deck_.files.push_back(name);
    deck_.contents.push_back(text.str());
    const std::string_view all = deck_.contents.back();

    int current = -1; // the keyword whose cards follow, -1 before the first
    bool ended = false;
    int line = 0;
    for (std::size_t pos = 0; pos < all.size() && !ended;) {
      const std::size_t eol = std::min(all.find('\n', pos), all.size());
      std::string_view raw = all.substr(pos, eol - pos);
      pos = eol + 1;
      ++line;
      if (!raw.empty() && raw.back() == '\r') {
        raw.remove_suffix(1);
      }
      if (!raw.empty() && raw.front() == '$') {
        if (current >= 0) {
          deck_.keywords[static_cast<std::size_t>(current)].comments.push_back(raw.substr(1));
        }
        continue;
      }
      if (!raw.empty() && raw.front() == '*') {
        current = keyword_line(raw, file, line, ended);
        continue;
      }
      if (current < 0) {
        if (trim(raw).empty()) {
          continue;
        }
        throw InputError(name, line, "", "a keyword line (*KEYWORD) before any data", shown(raw));
      }
      DeckKeyword& k = deck_.keywords[static_cast<std::size_t>(current)];
      const DeckCard card{file, line, raw};
      if (k.name == "INCLUDE") {
        include(path, card, depth);
        current = -1; // a further line would be a second file name: refused below
        continue;
      }
      if (k.name == "PARAMETER") {
        parameter(k, card);
      }
      k.cards.push_back(card);
    }
    if (main && !ended) {
      throw InputError(name, line, "*END", "the deck to end with *END", "the end of the file");
    }
  }

  /// Starts a keyword; returns its index, or -1 for *END and *KEYWORD (which take no cards).
  int keyword_line(std::string_view raw, int file, int line, bool& ended) {
    const std::string_view body = trim(raw.substr(1));
    const std::size_t space = body.find_first_of(" \t");
    std::string name = upper(body.substr(0, space));
    const std::string options =
        upper(space == std::string_view::npos ? std::string_view() : trim(body.substr(space)));
    bool long_format = long_;
    if (!name.empty() && (name.back() == '+' || name.back() == '-')) {
      long_format = name.back() == '+';
      name.pop_back();
    } else if (options == "+" || options == "-") { // "*NODE +"
      long_format = options == "+";
    }
    if (name == "END") {
      ended = true;
      return -1;
    }
    if (name == "KEYWORD") {
      const std::size_t at = options.find("LONG=");
      if (at != std::string::npos && at + 5 < options.size()) {
        const char c = options[at + 5];
        if (c != 'Y' && c != 'S' && c != 'N') {
          throw InputError(deck_.files[static_cast<std::size_t>(file)], line, "*KEYWORD LONG",
                           "Y, S or N", shown(options));
        }
        long_ = c == 'Y';
      }
      return -1;
    }
    deck_.keywords.push_back({std::move(name), long_format, file, line, {}, {}});
    return static_cast<int>(deck_.keywords.size()) - 1;
  }

  void include(const std::filesystem::path& from, const DeckCard& card, int depth) {
    const std::string_view file = trim(card.text);
    if (file.empty()) {
      throw InputError(deck_.files[static_cast<std::size_t>(card.file)], card.line, "*INCLUDE",
                       "a file name", "a blank line");
    }
    std::filesystem::path target(file);
    if (target.is_relative()) {
      target = from.parent_path() / target;
    }
    read_file(target, depth + 1, false);
  }

  /// PRMR (type R, I or C, then the name) and VAL pairs; in free format also "R, name, value".
  void parameter(const DeckKeyword& k, const DeckCard& card) {
    static constexpr std::array<int, 8> kWidths{10, 10, 10, 10, 10, 10, 10, 10};
    CardFields f(deck_, k, card, kWidths);
    std::vector<std::string> fields;
    for (std::size_t i = 0; i < 8; ++i) {
      fields.push_back(f.blank(i) ? std::string() : std::string(trim(raw_field(f, i))));
    }
    for (std::size_t i = 0; i + 1 < fields.size(); i += 2) {
      std::string prmr = fields[i];
      std::string value = fields[i + 1];
      if (prmr.empty() && value.empty()) {
        continue;
      }
      if (prmr.size() == 1 && i + 2 < fields.size()) { // "R", "name", "value"
        prmr += " " + fields[i + 1];
        value = fields[i + 2];
        ++i;
      }
      // A value without its PRMR field (found by fuzz/fuzz_lsdyna) has no type to read.
      const char type =
          prmr.empty() ? ' ' : static_cast<char>(std::toupper(static_cast<unsigned char>(prmr[0])));
      const std::string pname =
          prmr.empty() ? std::string() : upper(trim(std::string_view(prmr).substr(1)));
      if ((type != 'R' && type != 'I' && type != 'C') || pname.empty() || value.empty()) {
        f.fail(i, "PRMR", "a type R, I or C, a name and a value", shown(prmr + " " + value));
      }
      deck_.parameters.insert_or_assign(pname, value);
    }
  }

  static std::string raw_field(const CardFields& f, std::size_t i) {
    return f.blank(i) ? std::string() : f.text(i);
  }

  DeckText deck_;
  bool long_ = false;
};

} // namespace

std::string DeckText::where(const DeckCard& card) const {
  return fmt::format("{}:{}", files[static_cast<std::size_t>(card.file)], card.line);
}

DeckText read_keywords(const std::filesystem::path& path) {
  return KeywordReader().read(path);
}

CardFields::CardFields(const DeckText& deck, const DeckKeyword& keyword, std::size_t index,
                       std::span<const int> widths)
    : deck_(deck), keyword_(keyword), card_{keyword.file, keyword.line, {}} {
  if (index >= keyword.cards.size()) {
    throw InputError(deck.files[static_cast<std::size_t>(keyword.file)], keyword.line,
                     "*" + keyword.name, fmt::format("at least {} card(s)", index + 1),
                     fmt::format("{}", keyword.cards.size()));
  }
  card_ = keyword.cards[index];
  split(widths);
}

CardFields::CardFields(const DeckText& deck, const DeckKeyword& keyword, const DeckCard& card,
                       std::span<const int> widths)
    : deck_(deck), keyword_(keyword), card_(card) {
  split(widths);
}

void CardFields::split(std::span<const int> widths) {
  const std::string_view t = card_.text;
  if (t.find(',') != std::string_view::npos) {
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = t.find(',', start);
      fields_.push_back(t.substr(start, comma == std::string_view::npos ? comma : comma - start));
      if (comma == std::string_view::npos) {
        break;
      }
      start = comma + 1;
    }
    return;
  }
  std::size_t at = 0;
  for (const int w : widths) {
    const std::size_t width = keyword_.long_format ? 20 : static_cast<std::size_t>(w);
    fields_.push_back(at < t.size() ? t.substr(at, width) : std::string_view());
    at += width;
  }
}

bool CardFields::blank(std::size_t i) const {
  return i >= fields_.size() || trim(fields_[i]).empty();
}

std::string CardFields::text(std::size_t i) const {
  const std::string_view t = i < fields_.size() ? trim(fields_[i]) : std::string_view();
  const bool negated = t.starts_with("-&");
  if (!negated && !t.starts_with('&')) {
    return std::string(t);
  }
  const std::string name = upper(t.substr(negated ? 2 : 1));
  const auto it = deck_.parameters.find(name);
  if (it == deck_.parameters.end()) {
    fail(i, "&" + name, "a parameter defined by *PARAMETER", "none of that name");
  }
  const std::string& value = it->second;
  if (!negated) {
    return value;
  }
  return value.starts_with('-') ? value.substr(1) : "-" + value;
}

double CardFields::real(std::size_t i, std::string_view name, double fallback) const {
  if (blank(i)) {
    return fallback;
  }
  std::string t = text(i);
  for (char& c : t) {
    if (c == 'd' || c == 'D') {
      c = 'e';
    }
  }
  return parse<double>(i, name, t, "a number");
}

double CardFields::real(std::size_t i, std::string_view name) const {
  if (blank(i)) {
    fail(i, name, "a number", "a blank field");
  }
  return real(i, name, 0.0);
}

long CardFields::integer(std::size_t i, std::string_view name, long fallback) const {
  return blank(i) ? fallback : parse<long>(i, name, text(i), "an integer");
}

template <typename T>
T CardFields::parse(std::size_t i, std::string_view name, const std::string& t,
                    const char* expected) const {
  const char* first = t.data() + (t.starts_with('+') ? 1 : 0);
  T v{};
  const auto [end, ec] = std::from_chars(first, t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) {
    fail(i, name, expected, shown(t));
  }
  return v;
}

long CardFields::integer(std::size_t i, std::string_view name) const {
  if (blank(i)) {
    fail(i, name, "an integer", "a blank field");
  }
  return integer(i, name, 0);
}

void CardFields::fail(std::size_t i, std::string_view name, const std::string& expected,
                      const std::string& found) const {
  throw InputError(deck_.files[static_cast<std::size_t>(card_.file)], card_.line,
                   fmt::format("*{} {} (field {})", keyword_.name, name, i + 1), expected, found);
}

} // namespace dermadyn::io
