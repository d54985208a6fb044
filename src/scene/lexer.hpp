#pragma once

#include <memory>

#include "scene/token.hpp"

namespace solidray {

// Splits a whole source file into tokens. Comments (`//` to the end of the line and `/* */`,
// which nest) and white space are dropped. Throws InputError at the offending position for
// an unterminated comment or string, a stray character or a '#' without a directive name.
std::shared_ptr<const TokenizedFile> tokenize(std::shared_ptr<const SourceFile> file);

}  // namespace solidray
