#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace solidray {

// POV-Ray 3.7's reserved words (keywords of the scene language, directive names excluded).
// The parser uses the list to tell "a real feature solidray does not support yet" (a warning)
// from "a misspelt or undeclared identifier" (an error), and for "did you mean …?" hints.
bool is_reserved_word(std::string_view word);
// The same for a name whose hash_name (token.hpp) is known: an identifier token's name_hash.
bool is_reserved_word(std::string_view word, std::uint32_t hash);
std::span<const std::string_view> reserved_words();

// The directive names (#declare, #if, …) POV-Ray knows.
bool is_directive_name(std::string_view word);

}  // namespace solidray
