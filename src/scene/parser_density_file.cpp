// density_file df3 "file": the DF3 file of a density_file pattern, found like an image file
// and read once per scene (density_file.hpp has the format and the pattern).

#include <fmt/format.h>

#include "scene/parser_impl.hpp"

namespace solidray {

void Parser::parse_density_file(Pattern& pattern) {
  const TokenRef type = next();
  if (!type->is_word("df3")) error_expected("'df3' (the only density file type) after density_file", type);
  const Where at = peek().where();
  const std::string name = parse_string("naming the density file");
  const std::filesystem::path path = resolve_image_file(name, at, "density");
  std::error_code ec;
  std::string key = std::filesystem::weakly_canonical(path, ec).string();
  if (ec) key = path.string();
  auto cached = density_cache_.find(key);
  if (cached == density_cache_.end()) {
    std::shared_ptr<const DensityGrid> grid;
    try {
      grid = std::make_shared<const DensityGrid>(read_df3(path));
    } catch (const std::exception& e) {
      error(at, fmt::format("density_file \"{}\": {}", name, e.what()));
    }
    cached = density_cache_.emplace(key, std::move(grid)).first;
  }
  pattern.density_grid = cached->second;
  pattern.density_interpolate = 0;
}

}  // namespace solidray
