#include "ini_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "command_line.hpp"

namespace solidray {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// POV-Ray's booleans: on/off, true/false, yes/no, 1/0.
std::optional<bool> boolean(const std::string& value) {
  const std::string v = lower(value);
  if (v == "on" || v == "true" || v == "yes" || v == "1") return true;
  if (v == "off" || v == "false" || v == "no" || v == "0") return false;
  return std::nullopt;
}

// Compression=Q as POV-Ray 3.7 reads it for JPEG output: 0 and 1 mean its default quality
// 85, values are clipped to 0…100 (so below 0 is 85 too); what is not a number is left for
// --jpeg-quality to refuse.
std::string jpeg_quality(const std::string& value) {
  std::size_t used = 0;
  int q = 0;
  try {
    q = std::stoi(value, &used);
  } catch (const std::exception&) {
    return value;
  }
  if (used != value.size()) return value;
  q = std::clamp(q, 0, 100);
  return std::to_string(q <= 1 ? 85 : q);
}

}  // namespace

bool is_ini_argument(const std::string& arg) {
  return arg.size() > 4 && arg[0] != '-' && arg[0] != '+' && lower(arg.substr(arg.size() - 4)) == ".ini";
}

std::vector<std::string> ini_arguments(const std::filesystem::path& file, std::vector<std::string>& warnings) {
  std::ifstream in(file);
  if (!in) throw UsageError{fmt::format("cannot read the INI file '{}'", file.string())};
  const std::filesystem::path dir = file.parent_path();
  auto path_value = [&](const std::string& v) {
    const std::filesystem::path p(v);
    return (p.is_relative() && !dir.empty() ? dir / p : p).string();
  };
  // Options that are combined before they become arguments: the output name takes the
  // file type's extension when it has none, antialiasing is on only with Antialias=on.
  std::vector<std::string> out;
  std::optional<std::string> output_name, output_type, bits;
  std::optional<bool> antialias;
  std::optional<std::string> threshold;
  int number = 0;  // the line being read
  // One Key=Value option (keys are case-blind).
  auto key_value = [&](const std::string& raw_key, const std::string& value) {
    const std::string key = lower(raw_key);
    auto flag = [&](const char* option) {
      const auto b = boolean(value);
      if (!b) throw UsageError{fmt::format("{}:{}: '{}' is not on or off", file.string(), number, value)};
      if (*b) out.push_back(option);
    };
    if (key == "input_file_name") out.push_back(path_value(value));
    else if (key == "output_file_name") output_name = path_value(value);
    else if (key == "output_file_type") output_type = value;
    else if (key == "bits_per_color") bits = value;
    else if (key == "output_alpha") {
      const auto b = boolean(value);
      if (!b) throw UsageError{fmt::format("{}:{}: '{}' is not on or off", file.string(), number, value)};
      out.push_back(*b ? "+UA" : "-UA");  // as the switches: a later -UA or +UA wins
    } else if (key == "grayscale_output") {
      const auto b = boolean(value);
      if (!b) throw UsageError{fmt::format("{}:{}: '{}' is not on or off", file.string(), number, value)};
      // Off undoes an earlier +FNg or Grayscale_Output=on (POV-Ray then writes colour).
      out.push_back(*b ? "--grayscale" : "--no-grayscale");
    } else if (key == "width")
      out.insert(out.end(), {"-W", value});
    else if (key == "height") out.insert(out.end(), {"-H", value});
    else if (key == "work_threads") out.insert(out.end(), {"--threads", value});
    else if (key == "library_path") out.insert(out.end(), {"-L", path_value(value)});
    else if (key == "antialias") antialias = boolean(value).value_or(false);
    else if (key == "antialias_threshold") threshold = value;
    else if (key == "antialias_depth") out.insert(out.end(), {"--aa-depth", value});
    else if (key == "jitter") { if (boolean(value) == false) out.insert(out.end(), {"--jitter", "0"}); }
    else if (key == "jitter_amount") out.insert(out.end(), {"--jitter", value});
    else if (key == "sampling_method") out.push_back("+AM" + value);
    else if (key == "file_gamma") out.insert(out.end(), {"--file-gamma", value});
    else if (key == "compression") out.insert(out.end(), {"--jpeg-quality", jpeg_quality(value)});
    else if (key == "clock") out.insert(out.end(), {"--clock", value});
    else if (key == "initial_frame") out.insert(out.end(), {"--initial-frame", value});
    else if (key == "final_frame") out.insert(out.end(), {"--final-frame", value});
    else if (key == "initial_clock") out.insert(out.end(), {"--initial-clock", value});
    else if (key == "final_clock") out.insert(out.end(), {"--final-clock", value});
    else if (key == "subset_start_frame") out.insert(out.end(), {"--subset-start", value});
    else if (key == "subset_end_frame") out.insert(out.end(), {"--subset-end", value});
    else if (key == "cyclic_animation") flag("--cyclic");
    else if (key == "declare") out.insert(out.end(), {"--declare", value});
    else if (key == "display" || key == "display_gamma" || key == "verbose" || key == "pause_when_done" ||
             key == "output_to_file" || key == "test_abort" || key == "test_abort_count" || key == "draw_vistas" ||
             key == "preview_start_size" || key == "preview_end_size" || key == "create_ini" ||
             key == "remove_bounds" || key == "split_unions" || key == "bounding" || key == "bounding_threshold" ||
             key == "light_buffer" || key == "vista_buffer" || key == "all_console" || key == "debug_console" ||
             key == "fatal_console" || key == "render_console" || key == "statistic_console" ||
             key == "warning_console" || key == "histogram_type")
      return;  // nothing to do here: a display, messages, POV-Ray's own bounding
    else
      warnings.push_back(fmt::format("{}:{}: the INI option '{}' is not supported; ignored", file.string(), number,
                                     raw_key));
  };
  std::string line;
  while (std::getline(in, line)) {
    ++number;
    if (const auto semicolon = line.find(';'); semicolon != std::string::npos) line.erase(semicolon);
    line = trim(line);
    if (line.empty()) continue;
    if (line[0] == '[') break;  // the first section: the options before it are the INI's own
    const auto equals = line.find('=');
    if (equals == std::string::npos || line[0] == '+' || line[0] == '-') {
      // Switches (+W320) or a file name, as on the command line; several may share a line,
      // and so may a Key=Value among them (`+KFF20 +KC Declare=Fp=0`).
      std::istringstream words(line);
      for (std::string w; words >> w;) {
        if (w[0] == '+' || w[0] == '-')
          out.push_back(w);
        else if (const auto eq = w.find('='); eq != std::string::npos)
          key_value(w.substr(0, eq), w.substr(eq + 1));
        else
          out.push_back(path_value(w));
      }
      continue;
    }
    key_value(trim(line.substr(0, equals)), trim(line.substr(equals + 1)));
  }
  if (output_type) {
    const char t = static_cast<char>(std::toupper(static_cast<unsigned char>(output_type->empty() ? 'N' : (*output_type)[0])));
    out.push_back(std::string("+F") + t + (bits ? *bits : ""));
  } else if (bits) {
    out.insert(out.end(), {"--bit-depth", *bits});
  }
  if (output_name) {
    std::filesystem::path name(*output_name);
    if (!name.has_extension()) {
      const char t = output_type && !output_type->empty()
                         ? static_cast<char>(std::toupper(static_cast<unsigned char>((*output_type)[0])))
                         : 'N';
      name += t == 'P'                ? ".ppm"
              : t == 'T' || t == 'C' ? ".tga"
              : t == 'B'             ? ".bmp"
              : t == 'J'             ? ".jpg"
              : t == 'H'             ? ".hdr"
              : t == 'E'             ? ".exr"
                                     : ".png";
    }
    out.insert(out.end(), {"-o", name.string()});
  }
  if (antialias.value_or(false)) out.insert(out.end(), {"--antialias", threshold.value_or("0.3")});
  return out;
}

}  // namespace solidray
