#include <fmt/format.h>

#include <algorithm>

#include "scene/parser_impl.hpp"
#include "scene/parser_keywords.hpp"

namespace solidray {

namespace {

// Edit distance counting an insertion, deletion, substitution or swap of two neighbours as
// one edit (optimal string alignment).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::vector<DiagnosticNote> Parser::notes(const std::shared_ptr<const CallContext>& context) {
  std::vector<DiagnosticNote> out;
  std::size_t repeats = 0;  // of the last note, beyond it: a recursion says each call once
  auto flush = [&] {
    if (repeats > 0)
      out.push_back({out.back().loc, fmt::format("… and {} more call{} from the same place", repeats,
                                                 repeats == 1 ? "" : "s")});
    repeats = 0;
  };
  for (const CallContext* c = context.get(); c; c = c->parent.get()) {
    std::string text = c->macro_name.empty() ? std::string("included from here")
                       : c->function         ? fmt::format("in function '{}' called here", c->macro_name)
                                             : fmt::format("in macro '{}' called here", c->macro_name);
    if (!out.empty() && out.back().text == text && out.back().loc.line == c->loc.line &&
        out.back().loc.column == c->loc.column && out.back().loc.file == c->loc.file) {
      ++repeats;
      continue;
    }
    flush();
    out.push_back({c->loc, std::move(text)});
  }
  flush();
  return out;
}

void Parser::error_argument_count(TokenRef call, std::string_view kind, const std::string& name,
                                  const SourceLoc& defined, std::size_t expected, std::size_t given) {
  auto chain = notes(call.context);
  chain.push_back({defined, fmt::format("{} '{}' is defined here", kind, name)});
  throw InputError(call.loc(),
                   fmt::format("{} '{}' takes {} argument{} but {} {} given", kind, name, expected,
                               expected == 1 ? "" : "s", given, given == 1 ? "was" : "were"),
                   chain);
}

Parser::NestingGuard::NestingGuard(Parser& parser, const Where& where) : parser_(parser) {
  if (++parser_.nesting_depth_ > max_nesting_depth) {
    --parser_.nesting_depth_;
    parser_.error(where, fmt::format("nested more than {} levels deep", max_nesting_depth));
  }
}

std::string Parser::fill(std::string_view what, std::string_view detail) {
  const std::size_t at = what.find("{}");
  if (at == std::string_view::npos) return std::string(what);
  return std::string(what.substr(0, at)) + std::string(detail) + std::string(what.substr(at + 2));
}

void Parser::error(const Where& loc, const std::string& message) const {
  if (loc.file && loc.file == declined_less_file_ && loc.offset == declined_less_offset_)
    throw InputError(loc.loc(), message + " (a comparison needs parentheses: (A < B))", notes(loc.context));
  throw InputError(loc.loc(), message, notes(loc.context));
}

void Parser::error_expected(std::string_view expected, TokenRef found) const {
  error(found.where(), fmt::format("expected {} but found {}", expected, describe(*found)));
}

void Parser::error_undefined(TokenRef name) const {
  std::string message = fmt::format("undefined identifier '{}'", name->text);
  const std::string hint = suggestion(name->text);
  if (!hint.empty()) message += fmt::format("; did you mean '{}'?", hint);
  error(name.where(), message);
}

void Parser::warn(const Where& loc, const std::string& message) {
  if (deferring_) {
    deferring_->push_back({{}, loc, message});
    return;
  }
  scene_.warnings.push_back(format_diagnostic(loc.loc(), "warning", message, notes(loc.context)));
}

void Parser::warn_once(std::string_view feature, const Where& loc, const std::string& message) {
  if (deferring_) {
    for (const auto& d : *deferring_)
      if (d.feature == feature) return;
    deferring_->push_back({std::string(feature), loc, message});
    return;
  }
  if (warned_features_.emplace(feature).second) warn(loc, message);
}

void Parser::use_deferred_warnings(TokenRef name) {
  const auto it = deferred_warnings_.find(name->text);
  if (it == deferred_warnings_.end()) return;
  std::vector<DeferredWarning> pending = std::move(it->second);
  deferred_warnings_.erase(it);
  for (auto& d : pending) {
    if (deferring_) {
      // Used by another declaration in an include file: that one carries it on.
      deferring_->push_back(std::move(d));
      continue;
    }
    if (!d.feature.empty() && !warned_features_.insert(d.feature).second) continue;
    auto chain = notes(name.context);
    chain.insert(chain.begin(), DiagnosticNote{d.loc.loc(), fmt::format("in '{}', declared here", name->text)});
    scene_.warnings.push_back(format_diagnostic(name.loc(), "warning", d.message, chain));
  }
}

// The closest declared identifier or keyword: within one edit for names of up to four
// characters, two for longer ones. Ties go to identifiers, then alphabetical order.
std::string Parser::suggestion(const std::string& name) const {
  const std::size_t limit = name.size() <= 4 ? 1 : 2;
  if (name.size() < 2) return {};
  std::string best;
  std::size_t best_distance = limit + 1;
  auto consider = [&](std::string_view candidate) {
    if (candidate == name) return;
    const std::size_t longer = std::max(candidate.size(), name.size());
    if (longer - std::min(candidate.size(), name.size()) > limit) return;
    const std::size_t d = edit_distance(name, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = std::string(candidate);
    }
  };
  auto names = symbols_.names();
  std::sort(names.begin(), names.end());
  for (const auto& n : names) consider(n);
  for (const auto& k : reserved_words()) consider(k);
  return best;
}

}  // namespace solidray
