#include "command_line.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "ini_file.hpp"

namespace solidray {

namespace {

bool starts_with_ci(const std::string& s, const char* prefix) {
  for (std::size_t i = 0; prefix[i]; ++i)
    if (i >= s.size() || std::toupper(static_cast<unsigned char>(s[i])) != prefix[i]) return false;
  return true;
}

// Rewrites POV-Ray's `+X…` / `-X…` switches into solidray's own options, so one parser
// (CLI11) validates everything. POV-Ray switches are case-insensitive and take their value
// attached (+W320). Switches that POV-Ray users pass out of habit but that mean nothing here
// (display, no antialiasing) are accepted; ones we cannot honour yet give a warning.
std::vector<std::string> translate_povray_switches(const std::vector<std::string>& args,
                                                   std::vector<std::string>& warnings) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    // POV-Ray's INI options, which its command line also takes.
    if (starts_with_ci(a, "FILE_GAMMA=")) {
      out.insert(out.end(), {"--file-gamma", a.substr(11)});
      continue;
    }
    if (starts_with_ci(a, "DECLARE=")) {
      out.insert(out.end(), {"--declare", a.substr(8)});
      continue;
    }
    if (a == "--no-grayscale") {  // an INI file's Grayscale_Output=off
      std::erase(out, std::string("--grayscale"));
      continue;
    }
    if (starts_with_ci(a, "DISPLAY_GAMMA=")) {
      warnings.push_back(fmt::format("'{}': solidray has no preview display; ignored", a));
      continue;
    }
    const bool plus = !a.empty() && a[0] == '+';
    const bool minus = a.size() > 1 && a[0] == '-' && a[1] != '-';
    if (!plus && !minus) {
      out.push_back(a);
      continue;
    }
    const std::string body = a.substr(1);
    auto value = [&](std::size_t n) { return body.substr(n); };
    if (plus && starts_with_ci(body, "WT") && body.size() > 2) {
      out.insert(out.end(), {"--threads", value(2)});
    } else if (plus && starts_with_ci(body, "W") && body.size() > 1) {
      out.insert(out.end(), {"-W", value(1)});
    } else if (plus && starts_with_ci(body, "H") && body.size() > 1) {
      out.insert(out.end(), {"-H", value(1)});
    } else if (plus && starts_with_ci(body, "O") && body.size() > 1) {
      out.insert(out.end(), {"-o", value(1)});
    } else if (plus && (body[0] == 'F' || body[0] == 'f') && body.size() > 1) {
      // +F<type>[bits], POV-Ray's letters: N PNG, P PPM, T TGA, C run-length encoded TGA,
      // B BMP, J JPEG, H Radiance HDR, E OpenEXR; bits 8 or 16 (PNG and PPM hold 16).
      // +FNg and +FPg: grey images (POV-Ray 3.7 takes no bits after the g).
      const char type = char(std::toupper(static_cast<unsigned char>(body[1])));
      const bool grey = body.size() > 2 && (body[2] == 'g' || body[2] == 'G');
      const char* format = type == 'N'   ? "png"
                           : type == 'P' ? "ppm"
                           : type == 'T' ? "tga"
                           : type == 'C' ? "tga-rle"
                           : type == 'B' ? "bmp"
                           : type == 'J' ? "jpeg"
                           : type == 'H' ? "hdr"
                           : type == 'E' ? "exr"
                                         : nullptr;
      if (!format)
        throw UsageError{fmt::format("'{}': solidray writes PNG (+FN), PPM (+FP), TGA (+FT, +FC), BMP (+FB), JPEG "
                                     "(+FJ), Radiance HDR (+FH) and OpenEXR (+FE)",
                                     a)};
      out.insert(out.end(), {"--format", format});
      if (grey) {
        if ((type != 'N' && type != 'P') || body.size() > 3)
          throw UsageError{fmt::format("'{}': grey output is +FNg (PNG) or +FPg (PPM), with no bit count", a)};
        out.push_back("--grayscale");
      } else if (body.size() > 2) {
        out.insert(out.end(), {"--bit-depth", value(2)});
      }
    } else if (plus && starts_with_ci(body, "KFI") && body.size() > 3) {
      out.insert(out.end(), {"--initial-frame", value(3)});
    } else if (plus && starts_with_ci(body, "KFF") && body.size() > 3) {
      out.insert(out.end(), {"--final-frame", value(3)});
    } else if (plus && starts_with_ci(body, "KI") && body.size() > 2) {
      out.insert(out.end(), {"--initial-clock", value(2)});
    } else if (plus && starts_with_ci(body, "KF") && body.size() > 2) {
      out.insert(out.end(), {"--final-clock", value(2)});
    } else if (body == "KC" || body == "kc" || body == "Kc" || body == "kC") {
      if (plus) out.push_back("--cyclic");  // -KC: not cyclic, the default
    } else if (plus && starts_with_ci(body, "K") && body.size() > 1) {
      out.insert(out.end(), {"--clock", value(1)});
    } else if (plus && starts_with_ci(body, "SF") && body.size() > 2) {
      out.insert(out.end(), {"--subset-start", value(2)});
    } else if (plus && starts_with_ci(body, "EF") && body.size() > 2) {
      out.insert(out.end(), {"--subset-end", value(2)});
    } else if (plus && starts_with_ci(body, "L") && body.size() > 1) {
      out.insert(out.end(), {"-L", value(1)});
    } else if (plus && starts_with_ci(body, "I") && body.size() > 1) {
      out.push_back(value(1));
    } else if (body.size() == 2 && std::toupper(static_cast<unsigned char>(body[0])) == 'U' &&
               std::toupper(static_cast<unsigned char>(body[1])) == 'A') {
      // +UA: an alpha channel. -UA: none, also after an INI file's Output_Alpha=on or an
      // earlier +UA (the later switch wins, as in POV-Ray).
      if (plus) {
        out.push_back("--alpha");
      } else {
        std::erase(out, std::string("--alpha"));
      }
    } else if (body == "D" || body == "d") {
      // +D/-D (preview window): nothing to do.
    } else if (minus && (body == "A" || body == "a")) {
      // -A: antialiasing off (our default), also when an earlier +A or an INI file's
      // Antialias=on turned it on: as in POV-Ray, the later switch wins.
      for (std::size_t i = out.size(); i-- > 0;)
        if (out[i] == "--antialias") out.erase(out.begin() + std::ptrdiff_t(i), out.begin() + std::ptrdiff_t(std::min(i + 2, out.size())));
    } else if (starts_with_ci(body, "AM") && body.size() > 2) {
      // +AM1 is the method solidray implements; +AM2 (adaptive) falls back to it.
      if (value(2) != "1") warnings.push_back(fmt::format("'{}': only antialiasing method 1 is supported; using it", a));
    } else if (plus && (body[0] == 'A' || body[0] == 'a')) {
      out.insert(out.end(), {"--antialias", body.size() > 1 ? value(1) : "0.3"});
    } else if (plus && (body[0] == 'R' || body[0] == 'r') && body.size() > 1) {
      out.insert(out.end(), {"--aa-depth", value(1)});
    } else if ((body[0] == 'J' || body[0] == 'j') && body.size() >= 1) {
      out.insert(out.end(), {"--jitter", minus ? "0" : (body.size() > 1 ? value(1) : "1")});
    } else if (plus) {
      throw UsageError{fmt::format("unknown or unsupported POV-Ray switch '{}'", a)};
    } else {
      out.push_back(a);  // one of our own short options (-W 320, -o out.png, -q, -L dir)
    }
  }
  return out;
}

// NAME=VALUE of --declare (POV-Ray's Declare=NAME=VALUE): an identifier and a float.
std::pair<std::string, double> parse_declaration(const std::string& d) {
  const auto eq = d.find('=');
  const std::string name = d.substr(0, eq == std::string::npos ? 0 : eq);
  const bool identifier = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                          std::all_of(name.begin(), name.end(), [](char c) {
                            return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                          });
  double value = 0;
  std::size_t used = 0;
  bool number = false;
  if (eq != std::string::npos) {
    try {
      value = std::stod(d.substr(eq + 1), &used);
      number = used == d.size() - eq - 1 && std::isfinite(value);
    } catch (const std::exception&) {
    }
  }
  if (!identifier || !number)
    throw UsageError{fmt::format("--declare '{}': expected NAME=VALUE, an identifier and a number", d)};
  return {name, value};
}

}  // namespace

std::string help_text() {
  return R"(solidray — a ray tracer for implicit surfaces and constructive solid geometry

Usage: solidray [SCENE.pov | SETTINGS.ini] [options]

  SCENE.pov              the scene to render (POV-Ray scene language); without it,
                         the bundled demo scene (scenes/golfball.pov) is rendered
  SETTINGS.ini           POV-Ray's INI file: its Key=Value options (Input_File_Name, Width,
                         Final_Frame, …) and +switches, as if given here; later options
                         override them
  -o, --output FILE      output image (.png, .ppm, .tga, .bmp, .jpg, .hdr or .exr); default:
                         SCENE.png (or the --format's extension) beside the scene
      --format F         png, ppm, tga, tga-rle, bmp, jpeg, hdr or exr (default: from the
                         output's extension, a .tga uncompressed); HDR and OpenEXR hold
                         linear float RGB, unclamped (+FN, +FP, +FT, +FC, +FB, +FJ, +FH, +FE)
      --bit-depth N      8 or 16 bits per channel for PNG and PPM (default 8; +FN16)
      --jpeg-quality Q   JPEG quality from 2 to 100 (default 85; POV-Ray's Compression=Q)
      --file-gamma G     the gamma PNG and PPM samples are encoded for: srgb (default) or a
                         power-law gamma such as 2.2 (POV-Ray's File_Gamma=G)
      --alpha            write an alpha channel (POV-Ray's +UA, Output_Alpha=on): where the
                         camera sees the background the image is clear, through transparent
                         objects partly so; PNG, TGA and BMP hold straight alpha, OpenEXR
                         premultiplied; PPM, JPEG and HDR have none (a warning; the colour
                         is then over black)
      --grayscale        write one grey channel, POV-Ray's greyscale 0.297 R + 0.589 G + 0.114 B
                         of the linear colour (+FNg, +FPg, Grayscale_Output=on): PNG 16-bit
                         grey, encoded as the colour would be; PPM a PGM file whose grey
                         is linear, as POV-Ray 3.7 writes it
      --aov LIST         also write first-hit images beside the output, LIST from albedo,
                         normal, depth: OUT.albedo.png (pigment colour), OUT.normal.png
                         (world normal mapped to 0…1), OUT.depth.exr (ray distance); with
                         an .exr output all three are raw floats in .exr files
  -W, --width N          image width in pixels (default 800)
  -H, --height N         image height in pixels (default 600)
  -t, --threads N        render threads (default: all cores)
  -L, --library-path DIR folder searched for #include files (repeatable); searched after the
                         scene's folder and before /usr/share/povray-3.7/include
      --antialias T      POV-Ray's antialiasing (method 1) with threshold T (+A0.3)
      --aa-depth N       antialiasing samples per refined pixel: N × N (+R3, default 3)
      --jitter J         sub-pixel jitter, 0…1 of a sample cell (+J1 default, -J = 0);
                         deterministic: the same image for any thread count
      --samples N        N × N stratified samples in every pixel (ignored with --antialias)
  -q, --quiet            no progress bar, no statistics, no warnings
      --parse-only       parse and build the scene, print statistics and warnings, render
                         nothing (exit 0 when the scene is valid)
  -w, --no-warnings      do not print warnings
      --werror           treat warnings as errors (exit 1 before rendering)
      --clock F          render a still at this clock value (+K F)
      --initial-frame N  an animation's first frame (+KFI, default 1)
      --final-frame N    render the animation's frames up to N, each a numbered file
                         (out.png: out01.png … out12.png) with its own clock (+KFF)
      --initial-clock F  the clock of the first frame (+KI, default 0)
      --final-clock F    the clock of the last frame (+KF, default 1)
      --cyclic           the last frame stops one clock step short of the final clock (+KC)
      --subset-start N, --subset-end N
                         render only these frames of the animation (+SF, +EF)
      --max-iterations N #while/#for iterations allowed in all, and as many calls of user
                         functions (default 100000000)
      --declare NAME=V   declare the float identifier NAME = V before the scene is read
                         (repeatable; POV-Ray's Declare=NAME=V)
      --allow-path DIR   let the scene read and write (#fopen … write) files in DIR too
                         (repeatable); by default a scene reads only its own folder, the -L
                         folders and the standard includes, and writes only in its own folder
  -h, --help             this text
      --version          the version

POV-Ray's switches are understood too: +W320 +H240 +Oout.png +L/dir +WT2 +Iscene.pov,
+A[threshold] +AM1 +R<depth> +J[amount] -J, +FN[8|16|g] +FP[8|16|g] +FT +FC +FB +FJ +FH +FE, +UA -UA, +KFI +KFF +KI +KF +KC
+SF +EF +K, and -D / +D (no preview window) and -A (antialiasing off, its default; also
after an INI file's Antialias=on or an earlier +A) are accepted.

Exit status: 0 success, 1 scene, file or render error, 2 interrupted (Ctrl-C),
64 command-line usage error. A failed or interrupted render writes no image and leaves an
existing image in place.
)";
}

CommandLine parse_command_line(const std::vector<std::string>& raw_args) {
  CommandLine cl;
  // An INI file stands for its options, where it is named: later arguments override them.
  std::vector<std::string> expanded;
  for (const std::string& a : raw_args) {
    if (!is_ini_argument(a)) {
      expanded.push_back(a);
      continue;
    }
    const std::vector<std::string> from_ini = ini_arguments(a, cl.warnings);
    expanded.insert(expanded.end(), from_ini.begin(), from_ini.end());
  }
  std::vector<std::string> args = translate_povray_switches(expanded, cl.warnings);

  CLI::App app{"solidray", "solidray"};
  app.set_help_flag();  // help is handled by us, with our own text
  // An option given twice takes its last value, as in POV-Ray (an INI file's, then the
  // command line's); the repeatable ones (-L, --allow-path, --aov) collect every value.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  std::string scene, output;
  std::vector<std::string> libraries;
  app.add_option("scene", scene);
  app.add_option("-o,--output", output);
  app.add_option("-W,--width", cl.width)->check(CLI::Range(1, 65535));
  app.add_option("-H,--height", cl.height)->check(CLI::Range(1, 65535));
  app.add_option("-t,--threads", cl.threads)->check(CLI::Range(1, 1024));
  app.add_option("-L,--library-path", libraries)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--antialias", cl.antialias_threshold)->check(CLI::Range(0.0, 3.0));
  app.add_option("--aa-depth", cl.antialias_depth)->check(CLI::Range(1, 9));
  app.add_option("--jitter", cl.jitter)->check(CLI::Range(0.0, 1.0));
  app.add_option("--samples", cl.samples)->check(CLI::Range(1, 64));
  std::string format;
  app.add_option("--format", format)
      ->check(CLI::IsMember({"png", "ppm", "tga", "tga-rle", "bmp", "jpeg", "hdr", "exr"}));
  app.add_option("--jpeg-quality", cl.jpeg_quality)->check(CLI::Range(2, 100));
  app.add_option("--bit-depth", cl.bit_depth)->check(CLI::IsMember({8, 16}));
  std::string file_gamma;
  app.add_option("--file-gamma", file_gamma);
  std::vector<std::string> aovs;
  app.add_option("--aov", aovs)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)->delimiter(',')->check(CLI::IsMember({"albedo", "normal", "depth"}));
  app.add_flag("--alpha", cl.alpha);
  app.add_flag("--grayscale", cl.grayscale);
  app.add_flag("-q,--quiet", cl.quiet);
  app.add_flag("--parse-only", cl.parse_only);
  app.add_flag("-w,--no-warnings", cl.no_warnings);
  app.add_flag("--werror", cl.warnings_are_errors);
  app.add_option("--max-iterations", cl.max_iterations)->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62));
  std::vector<std::string> allowed;
  app.add_option("--allow-path", allowed)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  std::vector<std::string> declarations;
  app.add_option("--declare", declarations)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--clock", cl.animation.clock);
  app.add_option("--initial-frame", cl.animation.initial_frame)->check(CLI::Range(-999999999, 999999999));
  app.add_option("--final-frame", cl.animation.final_frame)->check(CLI::Range(-999999999, 999999999));
  app.add_option("--initial-clock", cl.animation.initial_clock);
  app.add_option("--final-clock", cl.animation.final_clock);
  app.add_flag("--cyclic", cl.animation.cyclic);
  app.add_option("--subset-start", cl.animation.subset_start);
  app.add_option("--subset-end", cl.animation.subset_end);
  app.add_flag("-h,--help", cl.help);
  app.add_flag("--version", cl.version);
  try {
    // CLI11 wants the arguments in reverse order when given as a vector.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    throw UsageError{what.empty() ? "invalid command line" : what};
  }
  if (!scene.empty()) cl.scene = scene;
  if (!output.empty()) cl.output = output;
  if (!format.empty()) cl.format = format;
  if (!file_gamma.empty()) {
    std::string lower;
    for (char c : file_gamma) lower += char(std::tolower(static_cast<unsigned char>(c)));
    if (lower != "srgb") {
      std::size_t used = 0;
      try {
        cl.file_gamma = std::stod(file_gamma, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != file_gamma.size() || !(cl.file_gamma >= 0.1 && cl.file_gamma <= 10))
        throw UsageError{fmt::format("--file-gamma: '{}' is neither srgb nor a gamma from 0.1 to 10", file_gamma)};
    }
  }
  for (const auto& aov : aovs) {
    cl.aov_albedo |= aov == "albedo";
    cl.aov_normal |= aov == "normal";
    cl.aov_depth |= aov == "depth";
  }
  for (const auto& l : libraries) cl.library_paths.emplace_back(l);
  for (const auto& a : allowed) cl.allowed_paths.emplace_back(a);
  for (const std::string& d : declarations) cl.declared.push_back(parse_declaration(d));
  const AnimationRequest& anim = cl.animation;
  if (!anim.final_frame && (anim.initial_frame || anim.cyclic || anim.subset_start || anim.subset_end))
    cl.warnings.push_back("frame options without a final frame (--final-frame, +KFF): one still is rendered");
  if (anim.final_frame && anim.clock)
    cl.warnings.push_back("--clock (+K) is ignored in an animation: each frame has its own clock");
  animation_frames(anim);  // a range that holds no frame is a usage error now, not after a parse
  return cl;
}

}  // namespace solidray
