#pragma once
/// @file lsdyna_keywords.hpp
/// An LS-DYNA keyword deck read into its keywords and their cards, with the deck's own rules:
/// `$` comments, `*INCLUDE` (a path relative to the including file), `*PARAMETER` (R, I and C
/// values, referenced as `&name` or `-&name` in any field), `*KEYWORD LONG=Y` and a keyword's
/// `+` (20-character fields) or `-` (standard fields) suffix, free format (a card with a comma
/// is split at its commas), `*END` (the main deck must have one; an included file may).
/// Written by hand: no Debian library reads LS-DYNA keywords. Every bad card is an InputError
/// naming the file, line, keyword and field.
///
///   const io::DeckText deck = io::read_keywords("model.k");
///   for (const io::DeckKeyword& k : deck.keywords) { ... io::CardFields f(deck, k, 0, kNode) ... }

#include "io/input_error.hpp"

#include <array>
#include <deque>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dermadyn::io {

/// One data line of a keyword.
struct DeckCard {
  int file;              ///< index into DeckText::files
  int line;              ///< 1-based
  std::string_view text; ///< into DeckText::contents
};

struct DeckKeyword {
  std::string name; ///< upper case, without '*' and the format suffix: "MAT_OGDEN_RUBBER"
  bool long_format; ///< 20-character fields
  int file;
  int line;
  std::vector<DeckCard> cards;
  std::vector<std::string_view> comments; ///< its '$' lines, the '$' dropped
};

struct DeckText {
  std::vector<std::string> files;    ///< the main deck, then each *INCLUDE in reading order
  std::deque<std::string> contents;  ///< each file's text (the cards view into it; a deque
                                     ///< keeps them in place as files are added)
  std::vector<DeckKeyword> keywords; ///< in reading order, *INCLUDEs expanded in place
  std::map<std::string, std::string, std::less<>> parameters; ///< upper-case name -> value
  /// "FILE:LINE" of a card, for messages.
  [[nodiscard]] std::string where(const DeckCard& card) const;
};

/// Reads `path` and the files it includes. Throws InputError for an unreadable file, an
/// *INCLUDE loop, a missing *END in the main deck, data before the first keyword, a bad
/// *PARAMETER card or a reference to an undefined parameter.
[[nodiscard]] DeckText read_keywords(const std::filesystem::path& path);

/// The fields of one card of a keyword: fixed columns (`widths`, the standard format's; all 20
/// in long format) or, for a card with a comma, its comma-separated values. Blank fields take
/// the caller's default, as LS-DYNA's do.
class CardFields {
public:
  /// Card `index` of `keyword`; throws InputError if the keyword has fewer cards.
  CardFields(const DeckText& deck, const DeckKeyword& keyword, std::size_t index,
             std::span<const int> widths);
  CardFields(const DeckText& deck, const DeckKeyword& keyword, const DeckCard& card,
             std::span<const int> widths);

  [[nodiscard]] bool blank(std::size_t i) const;
  /// The field's text, trimmed, a parameter reference replaced by its value.
  [[nodiscard]] std::string text(std::size_t i) const;
  /// A real field (Fortran's 1.0d-3 too); `fallback` when blank.
  [[nodiscard]] double real(std::size_t i, std::string_view name, double fallback) const;
  [[nodiscard]] double real(std::size_t i, std::string_view name) const;
  /// An integer field; `fallback` when blank.
  [[nodiscard]] long integer(std::size_t i, std::string_view name, long fallback) const;
  [[nodiscard]] long integer(std::size_t i, std::string_view name) const;
  /// An InputError at this card: key "*KEYWORD NAME (field i+1)".
  [[noreturn]] void fail(std::size_t i, std::string_view name, const std::string& expected,
                         const std::string& found) const;

private:
  void split(std::span<const int> widths);
  /// Field i's text `t` as a whole T (from_chars, a leading '+' allowed), or fail.
  template <typename T>
  [[nodiscard]] T parse(std::size_t i, std::string_view name, const std::string& t,
                        const char* expected) const;

  const DeckText& deck_;
  const DeckKeyword& keyword_;
  DeckCard card_;
  std::vector<std::string_view> fields_;
};

/// The card widths of the standard format (long format: every field 20).
inline constexpr std::array<int, 8> kTenWide{10, 10, 10, 10, 10, 10, 10, 10};
inline constexpr std::array<int, 6> kNodeWidths{8, 16, 16, 16, 8, 8};
inline constexpr std::array<int, 10> kElementWidths{8, 8, 8, 8, 8, 8, 8, 8, 8, 8};
inline constexpr std::array<int, 2> kCurvePointWidths{20, 20};

} // namespace dermadyn::io
