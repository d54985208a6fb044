#include "scene/parser.hpp"

#include <fmt/format.h>
#include <pthread.h>

#include <cstdint>
#include <exception>
#include <optional>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"
#include "scene/source_reader.hpp"

namespace solidray {

Parser::Parser(const ParseOptions& options) : options_(options) { set_default_texture(Texture{}); }

SceneDescription Parser::parse(std::shared_ptr<const SourceFile> main_file, std::filesystem::path dir) {
  // The scene file itself, which #fopen … write must not overwrite (empty for a text).
  if (std::error_code exists; std::filesystem::is_regular_file(main_file->path, exists))
    scene_file_ = file_cache_key(std::filesystem::absolute(main_file->path, exists));
  Frame main;
  main.kind = FrameKind::main;
  main.file = load(std::move(main_file)).get();
  main.pos = main.file->begin();
  main.dir = std::move(dir);
  std::error_code ec;
  auto add_root = [&](std::vector<std::filesystem::path>& roots, const std::filesystem::path& folder) {
    const auto canonical = std::filesystem::weakly_canonical(folder.empty() ? "." : folder, ec);
    if (!ec) roots.push_back(canonical);
  };
  // Reading: the scene's folder, the library paths, the standard includes, --allow-path
  // folders. Writing (#fopen … write): the scene's folder and --allow-path folders only.
  add_root(readable_roots_, main.dir);
  for (const auto& p : options_.library_paths) add_root(readable_roots_, p);
  if (!options_.standard_include_dir.empty()) add_root(readable_roots_, options_.standard_include_dir);
  add_root(writable_roots_, main.dir);
  for (const auto& p : options_.allowed_paths) {
    add_root(readable_roots_, p);
    add_root(writable_roots_, p);
  }
  scene_dir_ = main.dir;
  push_frame(std::move(main));
  for (const auto& [name, value] : options_.declared) symbols_.declare(name, Numeric::scalar(value));
  // Room for the objects of most scenes at once: a vector grown by doubling writes each
  // object again into fresh memory at every growth, and a fresh page costs a fault of
  // ~10 µs on these VMs (~0.2 ms for a 2 MB huge page: the program's heap is in huge pages,
  // core/huge_pages.hpp). Reserved memory is only address space until written.
  scene_.objects.reserve(initial_object_capacity);
  while (peek()->kind != TokenKind::end_of_file) parse_statement();
  close_written_files();
  // POV-Ray's rule: a scene that never says #version is read as 3.62 (legacy gamma). An
  // include file that saves `version` and restores it counts as having set it.
  scene_.language_version = version_set_ ? version_ : 3.62;
  return std::move(scene_);
}

namespace {

// The evaluator recurses for nested expressions, object blocks and macro calls (bounded by
// Parser::max_nesting_depth and max_macro_depth). It runs on a thread whose stack fits those
// bounds in any build type, rather than on the caller's stack (often 8 MiB, which a debug
// build exhausts first). The pages are only committed when touched.
constexpr std::size_t parser_stack_bytes = std::size_t{256} << 20;

SceneDescription parse_on_large_stack(std::shared_ptr<const SourceFile> file, std::filesystem::path dir,
                                      const ParseOptions& options) {
  struct Job {
    std::shared_ptr<const SourceFile> file;
    std::filesystem::path dir;
    const ParseOptions* options;
    std::optional<SceneDescription> result;
    std::exception_ptr error;
  } job{std::move(file), std::move(dir), &options, std::nullopt, nullptr};
  auto run = [](void* arg) -> void* {
    auto* j = static_cast<Job*>(arg);
    try {
      j->result = Parser(*j->options).parse(std::move(j->file), std::move(j->dir));
    } catch (...) {
      j->error = std::current_exception();
    }
    return nullptr;
  };
  pthread_attr_t attr;
  pthread_t thread;
  bool started = pthread_attr_init(&attr) == 0;
  started = started && pthread_attr_setstacksize(&attr, parser_stack_bytes) == 0 &&
            pthread_create(&thread, &attr, run, &job) == 0;
  pthread_attr_destroy(&attr);
  if (started) {
    pthread_join(thread, nullptr);
  } else {
    run(&job);  // no thread available: parse here, with the caller's stack
  }
  if (job.error) std::rethrow_exception(job.error);
  return std::move(*job.result);
}

}  // namespace

SceneDescription parse_scene_file(const std::filesystem::path& path, const ParseOptions& options) {
  auto text = read_whole_file(path);
  if (!text) throw InputError(fmt::format("cannot open scene file '{}'", path.string()));
  auto file = std::make_shared<SourceFile>();
  file->path = path.string();
  file->text = std::move(*text);
  return parse_on_large_stack(std::move(file), path.parent_path(), options);
}

SceneDescription parse_scene_text(const std::string& name, const std::string& text, const ParseOptions& options) {
  auto file = std::make_shared<SourceFile>();
  file->path = name;
  file->text = text;
  return parse_on_large_stack(std::move(file), std::filesystem::path(), options);
}

}  // namespace solidray
