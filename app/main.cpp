// solidray: the command-line program. It reads a scene, builds it, renders it on every
// core and writes the image atomically; see help_text() for the options and exit statuses.

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "core/color.hpp"
#include "core/error.hpp"
#include "core/huge_pages.hpp"
#include "image/float_image.hpp"
#include "image/image.hpp"
#include "image/png_stream.hpp"
#include "progress.hpp"
#include "render/aov.hpp"
#include "render/renderer.hpp"
#include "scene/parser.hpp"
#include "scene/scene.hpp"

namespace fs = std::filesystem;
using namespace solidray;

namespace {

// Ctrl-C: while parsing or building there is nothing to save, so the program ends at once;
// while rendering the flag stops the render threads, and no image is written.
std::atomic<bool> interrupted{false};
std::atomic<bool> rendering{false};

void on_interrupt(int) {
  if (!rendering.load()) _exit(exit_interrupted);
  interrupted.store(true);
}

fs::path bundled_demo() {
  // The demo is found beside the executable's source tree (build/app/solidray →
  // scenes/golfball.pov), or where the build was configured from.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path())
      if (fs::exists(dir / "scenes/golfball.pov")) return dir / "scenes/golfball.pov";
  }
  return fs::path(SOLIDRAY_SOURCE_DIR) / "scenes/golfball.pov";
}

// --format's names, their formats and the extension a file of each gets.
struct FormatName {
  const char* name;
  ImageFormat format;
  const char* extension;
};
constexpr FormatName format_names[] = {
    {"png", ImageFormat::png, ".png"},  {"ppm", ImageFormat::ppm, ".ppm"},      {"tga", ImageFormat::tga, ".tga"},
    {"tga-rle", ImageFormat::tga_rle, ".tga"}, {"bmp", ImageFormat::bmp, ".bmp"}, {"jpeg", ImageFormat::jpeg, ".jpg"},
    {"hdr", ImageFormat::hdr, ".hdr"},  {"exr", ImageFormat::exr, ".exr"},
};

ImageFormat format_named(const std::string& name) {
  for (const FormatName& f : format_names)
    if (name == f.name) return f.format;
  return ImageFormat::png;  // (--format accepts only the names above)
}

const char* extension_of(ImageFormat format) {
  for (const FormatName& f : format_names)
    if (format == f.format) return f.extension;
  return ".png";
}

// Writes a film in `format`: encoded colour (bits per channel), or linear floats; `grey`
// (PNG and PPM only): one grey channel.
void write_film(const Film& film, const fs::path& path, ImageFormat format, int bits, const OutputEncoding& encoding,
                int jpeg_quality, bool grey = false) {
  if (grey) {
    // POV-Ray 3.7's grey output (measured from its +FNg and +FPg files): the greyscale
    // 0.297 R + 0.589 G + 0.114 B of the linear colour, before clamping (pure red 3 is
    // white), then encoded as a colour would be, in a 16-bit grey PNG whatever the bit
    // depth asked for; a PGM file's grey stays linear (pure red is 0.297·65535 in 16 bits).
    Film grey_film = film;
    for (Color& c : grey_film.pixels) c = Color(greyscale(c));
    const bool pgm = format == ImageFormat::ppm;
    Image image = encode_film(grey_film, pgm ? OutputEncoding{false, 1.0} : encoding, pgm ? bits : 16,
                              holds_alpha(format));
    image.grey = true;
    write_image(image, path, format, jpeg_quality);
    return;
  }
  // A film with background shares (--alpha) gets alpha where the format has it.
  if (format == ImageFormat::exr)
    write_exr(linear_film(film, encoding), path);
  else if (format == ImageFormat::hdr)
    write_hdr(linear_film(film, encoding, false), path);
  else
    write_image(encode_film(film, encoding, bits, holds_alpha(format)), path, format, jpeg_quality);
}

// OUT.png → OUT.albedo.png: the first-hit images sit beside the image, named after it.
fs::path aov_path(const fs::path& output, const char* aov, ImageFormat format) {
  return fs::path(output).replace_extension(std::string(".") + aov + extension_of(format));
}

Film film_of(const FloatImage& image) {
  Film film(image.width, image.height);
  for (std::size_t i = 0; i < film.pixels.size(); ++i)
    film.pixels[i] = Color(image.samples[3 * i], image.samples[3 * i + 1], image.samples[3 * i + 2]);
  return film;
}

// Writes the requested first-hit images. The albedo is written like the image (encoded, or
// linear in HDR and EXR); the normal is mapped from [−1, 1] to [0, 1] without gamma, except
// in EXR, where it is the raw floats. The depth is always an EXR file (a distance is not a
// colour, and misses are +∞).
void write_aovs(const AovImages& aovs, const fs::path& output, ImageFormat format, int bits,
                const OutputEncoding& encoding, int jpeg_quality) {
  if (aovs.albedo) write_film(film_of(*aovs.albedo), aov_path(output, "albedo", format), format, bits, encoding, jpeg_quality);
  if (aovs.normal) {
    if (format == ImageFormat::exr) {
      write_exr(*aovs.normal, aov_path(output, "normal", format));
    } else {
      Film film = film_of(*aovs.normal);
      for (Color& c : film.pixels) c = Color(0.5 * c.r + 0.5, 0.5 * c.g + 0.5, 0.5 * c.b + 0.5);
      write_film(film, aov_path(output, "normal", format), format, bits, OutputEncoding{false, 1.0}, jpeg_quality);
    }
  }
  if (aovs.depth) write_exr(*aovs.depth, aov_path(output, "depth", ImageFormat::exr));
}

// Ends a successful run without tearing anything down. By the time it is called the image
// files are complete and renamed into place (the writers rename before they return) and the
// statistics are printed; what is left — destroying the scene (a few thousand shapes and
// materials), releasing Embree's device, stopping TBB's worker threads, running the static
// destructors of every library — gives back memory and threads that the kernel reclaims
// when the process ends anyway. The streams are flushed here because _exit does not.
[[noreturn]] void end_process(int status) {
  std::fflush(stdout);
  std::fflush(stderr);
  _exit(status);
}

// "scene.pov", or "scene.pov frame 7" in an animation: the first line of the statistics.
std::string frame_title(const fs::path& scene_path, const FrameValues& frame) {
  const std::string name = scene_path.filename().string();
  return frame.animated ? fmt::format("{} frame {} (clock {:g})", name, frame.frame_number, frame.clock) : name;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What every frame of a run shares.
struct RunSetup {
  fs::path scene_path;
  ImageFormat format;
  AovRequest aov_request;
  int threads;
  bool show_warnings;
  std::vector<std::string> warnings;  // about the output as the options ask for it (--werror counts them)
};

// Parses, builds, renders and writes one frame (the only one of a still); prints its
// statistics. Returns the exit status.
int render_frame(const CommandLine& cl, const RunSetup& setup, const fs::path& output, const FrameValues& frame) {
  const fs::path& scene_path = setup.scene_path;
  const ImageFormat format = setup.format;
  const AovRequest& aov_request = setup.aov_request;
  const int threads = setup.threads;
  const bool show_warnings = setup.show_warnings;
  // Before any work: a bad output path is not found after a long render.
  if (!cl.parse_only) {
    check_writable(output);
    if (aov_request.albedo) check_writable(aov_path(output, "albedo", format));
    if (aov_request.normal) check_writable(aov_path(output, "normal", format));
    if (aov_request.depth) check_writable(aov_path(output, "depth", ImageFormat::exr));
    // OpenEXR and libjpeg are modules loaded on demand: a missing one is found now, not
    // after the render.
    if (format == ImageFormat::exr || aov_request.depth) load_exr_codec();
    if (format == ImageFormat::jpeg) load_jpeg_codec();
  }
  ParseOptions parse_options;
  parse_options.library_paths = cl.library_paths;
  parse_options.image_width = cl.width;
  parse_options.image_height = cl.height;
  parse_options.max_iterations = cl.max_iterations;
  parse_options.allowed_paths = cl.allowed_paths;
  parse_options.declared = cl.declared;
  parse_options.clock = frame.clock;
  parse_options.clock_delta = frame.clock_delta;
  parse_options.clock_on = frame.clock_on;
  parse_options.frame_number = frame.frame_number;
  parse_options.initial_frame = frame.initial_frame;
  parse_options.final_frame = frame.final_frame;
  parse_options.initial_clock = frame.initial_clock;
  parse_options.final_clock = frame.final_clock;

  // A PNG is encoded as the render goes and needs no whole film (RenderOptions::keep_film);
  // for the other formats the film is allocated (and its pages faulted in, the slow part) on
  // another thread while the scene is parsed on this one; see render() in renderer.hpp.
  const bool streamed_png = format == ImageFormat::png && !cl.alpha && !cl.grayscale;  // (alpha, grey: film.hpp)
  std::future<Film> film_ahead;
  if (!cl.parse_only && !streamed_png)
    film_ahead = std::async(std::launch::async, [w = cl.width, h = cl.height] { return Film(w, h); });

  auto start = std::chrono::steady_clock::now();
  const SceneDescription description = parse_scene_file(scene_path, parse_options);
  const double parse_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  const Scene scene = build_scene(description);
  const double build_seconds = seconds_since(start);
  if (show_warnings || cl.warnings_are_errors)
    for (const auto& w : scene.warnings) fmt::print(stderr, "{}", w.ends_with('\n') ? w : w + "\n");
  if (cl.warnings_are_errors && !(scene.warnings.empty() && cl.warnings.empty() && setup.warnings.empty())) {
    fmt::print(stderr, "solidray: error: {} warning(s) and --werror; nothing rendered\n",
               scene.warnings.size() + cl.warnings.size() + setup.warnings.size());
    return exit_error;
  }
  if (cl.parse_only) {
    if (!cl.quiet)
      fmt::print(stderr,
                 "{}: parsed and built\n"
                 "  objects   {} finite, {} infinite; {} lights; {} warnings\n"
                 "  time      parse {:.3f}s, build {:.3f}s\n",
                 frame_title(scene_path, frame), scene.finite_objects, scene.infinite_objects, scene.lights.size(),
                 scene.warnings.size(), parse_seconds, build_seconds);
    return exit_success;
  }

  // The file's encoding: the scene's gamma rules, and the file gamma of the command line.
  OutputEncoding encoding = scene.encoding;
  encoding.file_gamma = cl.file_gamma;

  std::atomic<std::int64_t> pixels_done{0};
  RenderOptions render_options;
  render_options.width = cl.width;
  render_options.height = cl.height;
  render_options.antialiasing.enabled = cl.antialias_threshold.has_value();
  render_options.antialiasing.threshold = cl.antialias_threshold.value_or(0.3);
  render_options.antialiasing.depth = cl.antialias_depth;
  render_options.antialiasing.jitter = cl.jitter;
  render_options.samples = cl.samples;
  render_options.alpha = cl.alpha;
  render_options.pixels_done = &pixels_done;
  render_options.cancel = &interrupted;

  // A PNG is encoded while the render runs: each row of tiles, once finished, is quantised
  // and handed to the band encoder, which deflates every band as soon as it is complete. The
  // bytes are those write_image would give for the finished film.
  std::optional<FilmEncoder> film_encoder;
  std::optional<PngStreamEncoder> png;
  if (streamed_png) {
    film_encoder.emplace(encoding, cl.bit_depth);
    png.emplace(cl.width, cl.height, cl.bit_depth, encoding.gamma_correct ? encoding.file_gamma : 0.0);
    render_options.keep_film = false;
    render_options.rows_done = [&](const FilmRows& rows) {
      std::vector<std::uint16_t> samples(std::size_t(rows.y1 - rows.y0) * std::size_t(rows.width) * 3);
      film_encoder->encode_rows(rows, samples.data());
      png->add_rows(rows.y0, rows.y1, samples.data());
    };
  }

  start = std::chrono::steady_clock::now();
  rendering = true;
  std::optional<RenderResult> result;
  {
    std::optional<ProgressBar> bar;
    if (!cl.quiet && isatty(STDERR_FILENO)) bar.emplace(pixels_done, std::int64_t(cl.width) * cl.height);
    result = streamed_png ? render(scene, render_options) : render(scene, render_options, film_ahead.get());
  }
  AovImages aovs;
  if (!result->cancelled) aovs = render_aovs(scene, render_options, aov_request);
  const double render_seconds = seconds_since(start);
  if (result->cancelled || interrupted) {
    fmt::print(stderr, "solidray: interrupted; no image written\n");
    return exit_interrupted;
  }
  if (const std::uint64_t lost = scene.accel->untraceable_rays(); lost > 0 && show_warnings)
    fmt::print(stderr,
               "solidray: warning: {} ray{} had coordinates beyond ±1.8e18 or not numbers (a degenerate camera, "
               "such as a zero-length right or up vector, or a huge scale?) and saw no bounded object\n",
               lost, lost == 1 ? "" : "s");
  // A Ctrl-C from here on only sets the flag: the image being written is complete and good.
  start = std::chrono::steady_clock::now();
  if (png)
    png->write(output);
  else
    write_film(result->film, output, format, cl.bit_depth, encoding, cl.jpeg_quality, cl.grayscale);
  write_aovs(aovs, output, format, cl.bit_depth, encoding, cl.jpeg_quality);
  const double write_seconds = seconds_since(start);
  if (interrupted) return exit_interrupted;

  if (!cl.quiet) {
    const auto& rays = result->rays;
    fmt::print(stderr,
               "{}: {}x{} pixels, {} threads\n"
               "  objects   {} finite, {} infinite; {} lights\n"
               "  rays      {} camera, {} shadow, {} reflected, {} transmitted, {}{} in all\n"
               "  time      parse {:.3f}s, build {:.3f}s, render {:.3f}s, write {:.3f}s\n"
               "  speed     {:.2f} Mrays/s\n"
               "  wrote     {}\n",
               frame_title(scene_path, frame), cl.width, cl.height, threads, scene.finite_objects,
               scene.infinite_objects, scene.lights.size(), rays.camera, rays.shadow, rays.reflected,
               rays.transmitted, rays.radiosity > 0 ? fmt::format("{} radiosity, ", rays.radiosity) : "", rays.total(),
               parse_seconds,
               build_seconds, render_seconds, write_seconds, rays.total() / std::max(render_seconds, 1e-9) / 1e6, output.string());
  }
  return exit_success;
}

int run(const CommandLine& cl) {
  RunSetup setup;
  setup.scene_path = cl.scene ? *cl.scene : bundled_demo();  // no demo search when a scene is given
  const fs::path& scene_path = setup.scene_path;
  if (!fs::exists(scene_path)) throw InputError(fmt::format("cannot open scene file '{}': no such file", scene_path.string()));
  if (fs::is_directory(scene_path)) throw InputError(fmt::format("'{}' is a folder, not a scene file", scene_path.string()));
  const std::optional<ImageFormat> chosen = cl.format ? std::optional(format_named(*cl.format)) : std::nullopt;
  const fs::path output =
      cl.output.value_or(fs::path(scene_path).replace_extension(extension_of(chosen.value_or(ImageFormat::png))));
  setup.format = chosen ? *chosen : format_from_extension(output);
  if (cl.bit_depth != 8 && !holds_16_bits(setup.format) && !holds_floats(setup.format))
    throw UsageError{fmt::format("--bit-depth {}: only PNG and PPM files hold more than 8 bits per channel",
                                 cl.bit_depth)};
  if (cl.grayscale && setup.format != ImageFormat::png && setup.format != ImageFormat::ppm)
    throw UsageError{"--grayscale (+FNg, +FPg, Grayscale_Output=on): only PNG and PPM files are written grey"};
  setup.aov_request = AovRequest{cl.aov_albedo, cl.aov_normal, cl.aov_depth};
  setup.show_warnings = !cl.quiet && !cl.no_warnings;
  // As POV-Ray 3.7 (which warns for PPM and JPEG, and writes HDR so silently): the colour
  // is written premultiplied, the background left out — over black.
  if (cl.alpha && !holds_alpha(setup.format))
    setup.warnings.push_back(fmt::format("--alpha (+UA): {} files have no alpha channel; the image is written over black",
                                         setup.format == ImageFormat::ppm    ? "PPM"
                                         : setup.format == ImageFormat::jpeg ? "JPEG"
                                                                             : "Radiance HDR"));
  if (setup.show_warnings) {
    for (const auto& w : cl.warnings) fmt::print(stderr, "solidray: warning: {}\n", w);
    for (const auto& w : setup.warnings) fmt::print(stderr, "solidray: warning: {}\n", w);
  }
  setup.threads = cl.threads > 0 ? cl.threads : tbb::info::default_concurrency();
  tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism, setup.threads);

  // Each frame of an animation is parsed, built and rendered on its own (the scene may
  // change with the clock); the first frame that fails ends the run.
  for (const FrameValues& frame : animation_frames(cl.animation)) {
    const int status = render_frame(cl, setup, frame_output(output, frame, cl.animation), frame);
    if (status != exit_success) return status;
  }
  end_process(exit_success);
}

}  // namespace

int main(int argc, char** argv) {
  solidray::place_heap_in_huge_pages();
  std::signal(SIGINT, on_interrupt);
  CommandLine cl;
  try {
    cl = parse_command_line(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    fmt::print(stderr, "solidray: {}\nRun 'solidray --help' for the options.\n", e.message);
    return exit_usage;
  }
  if (cl.help) {
    fmt::print("{}", help_text());
    return exit_success;
  }
  if (cl.version) {
    fmt::print("solidray {}\n", SOLIDRAY_VERSION);
    return exit_success;
  }
  try {
    return run(cl);
  } catch (const UsageError& e) {  // an option the chosen output cannot take (--bit-depth 16 with +FB)
    fmt::print(stderr, "solidray: {}\nRun 'solidray --help' for the options.\n", e.message);
    return exit_usage;
  } catch (const InputError& e) {
    fmt::print(stderr, "{}", format_error(e));
  } catch (const std::exception& e) {
    fmt::print(stderr, "solidray: error: {}\n", e.what());
  }
  return exit_error;
}
