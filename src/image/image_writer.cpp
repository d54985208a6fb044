// Output files: choosing the format, checking the destination before a render, and writing
// atomically (temporary file in the same folder, then renamed over the target, so a reader
// never sees a half-written image and a failed write never destroys the previous one).
//
// The file is not fsync'ed: that guards only against power loss in the seconds after a
// write, and it cost 11 ms per image (bench: as much as encoding an 800×600 frame), the
// largest fixed cost of a small interactive render. Renderers (POV-Ray included) do not
// sync their output; the rename still protects against every failure of the process.

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "core/error.hpp"
#include "image/image.hpp"
#include "image/image_codecs.hpp"

namespace solidray {
namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& path) { return fmt::format("'{}'", path.string()); }

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

fs::path folder_of(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// A name no other writer uses: hidden, in the target's folder (rename is only atomic within
// one file system), unique per process and per call.
fs::path temporary_path_for(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string name = fmt::format(".{}.tmp-{}-{}", target.filename().string(), ::getpid(), counter.fetch_add(1));
  return folder_of(target) / name;
}

// Writes all of `bytes` to a new file at `path` (which must not exist yet) with permission
// bits `mode` (when given; else 0666 less the umask), and flushes it to disk. Returns 0, or the errno of the first
// failure, in which case the partial file has been removed again.
int write_new_file(const fs::path& path, const std::vector<std::uint8_t>& bytes, std::optional<mode_t> mode) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return errno;
  int error = 0;
  if (mode && ::fchmod(fd, *mode) != 0) error = errno;
  std::size_t done = 0;
  while (error == 0 && done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    done += std::size_t(n);
  }
  // close reports deferred write errors on network file systems.
  if (::close(fd) != 0 && error == 0 && errno != EINTR) error = errno;
  if (error != 0) ::unlink(path.c_str());
  return error;
}

// Why `path` cannot be the destination, or an empty string when it can.
std::string destination_problem(const fs::path& path) {
  if (path.empty()) return "no output file given";
  if (!path.has_filename()) return quoted(path) + " names a folder, not a file";
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) return quoted(path) + " is a folder";
  if (fs::exists(status) && !fs::is_regular_file(status))
    return "cannot write " + quoted(path) + ": not a regular file";
  if (fs::is_regular_file(status) && ::access(path.c_str(), W_OK) != 0)
    return "cannot write " + quoted(path) + ": the existing file is read-only";
  const fs::path folder = folder_of(path);
  const fs::file_status folder_status = fs::status(folder, ec);
  if (!fs::exists(folder_status))
    return "cannot write " + quoted(path) + ": folder " + quoted(folder) + " does not exist";
  if (!fs::is_directory(folder_status))
    return "cannot write " + quoted(path) + ": " + quoted(folder) + " is not a folder";
  return {};
}

}  // namespace

namespace detail {

void validate_image(const Image& image) {
  if (image.bits != 8 && image.bits != 16)
    throw std::invalid_argument("image has " + std::to_string(image.bits) + " bits per sample (need 8 or 16)");
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument("image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " is empty");
  if (image.samples.size() != std::size_t(image.width) * std::size_t(image.height) * 3)
    throw std::invalid_argument("image has " + std::to_string(image.samples.size()) + " samples, expected " +
                                std::to_string(std::size_t(image.width) * std::size_t(image.height) * 3));
  if (!image.alpha.empty() && image.alpha.size() != std::size_t(image.width) * std::size_t(image.height))
    throw std::invalid_argument("image has " + std::to_string(image.alpha.size()) + " alpha samples, expected " +
                                std::to_string(std::size_t(image.width) * std::size_t(image.height)));
  const std::uint16_t limit = image.max_value();
  auto above = [limit](std::uint16_t s) { return s > limit; };
  if (std::any_of(image.samples.begin(), image.samples.end(), above) ||
      std::any_of(image.alpha.begin(), image.alpha.end(), above))
    throw std::invalid_argument("image sample exceeds " + std::to_string(limit) + " for " + std::to_string(image.bits) +
                                "-bit output");
}

}  // namespace detail

ImageFormat format_from_extension(const fs::path& path) {
  const std::string extension = lowercase(path.extension().string());
  if (extension == ".png") return ImageFormat::png;
  if (extension == ".ppm") return ImageFormat::ppm;
  if (extension == ".tga") return ImageFormat::tga;
  if (extension == ".bmp") return ImageFormat::bmp;
  if (extension == ".jpg" || extension == ".jpeg") return ImageFormat::jpeg;
  if (extension == ".hdr") return ImageFormat::hdr;
  if (extension == ".exr") return ImageFormat::exr;
  const char* choices = "(use .png, .ppm, .tga, .bmp, .jpg, .hdr or .exr)";
  if (extension.empty()) throw InputError("output file " + quoted(path) + " has no extension " + choices);
  throw InputError("unsupported output format '" + path.extension().string() + "' " + choices);
}

void check_writable(const fs::path& path) {
  if (const std::string problem = destination_problem(path); !problem.empty()) throw InputError(problem);
  // Permissions, read-only mounts and ACLs are only known for sure by trying.
  const fs::path probe = temporary_path_for(path);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    const int error = errno;
    throw InputError("cannot write " + quoted(path) + ": folder " + quoted(folder_of(path)) + " is not writable (" +
                     std::strerror(error) + ")");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

namespace detail {

void write_file_atomically(const std::vector<std::uint8_t>& bytes, const fs::path& path) {
  if (const std::string problem = destination_problem(path); !problem.empty()) throw std::runtime_error(problem);
  // Writing through a symbolic link replaces the file it points to, not the link.
  fs::path target = path;
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    const fs::path resolved = fs::weakly_canonical(path, ec);
    if (!ec) target = resolved;
  }

  // A replaced file keeps its permission bits; a new one gets the usual 0666 less umask.
  std::optional<mode_t> mode;
  if (struct stat existing; ::stat(target.c_str(), &existing) == 0) mode = existing.st_mode & 07777;

  const fs::path temporary = temporary_path_for(target);
  if (const int error = write_new_file(temporary, bytes, mode); error != 0) {
    throw std::runtime_error("cannot write " + quoted(path) + ": " + std::strerror(error));
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    ::unlink(temporary.c_str());
    throw std::runtime_error("cannot write " + quoted(path) + ": " + ec.message());
  }
}

}  // namespace detail

void write_image(const Image& image, const fs::path& path, ImageFormat format, int jpeg_quality) {
  auto bytes = [&]() -> std::vector<std::uint8_t> {
    switch (format) {
      case ImageFormat::png: return detail::encode_png(image);
      case ImageFormat::ppm: return detail::encode_ppm(image);
      case ImageFormat::tga: return detail::encode_tga(image, false);
      case ImageFormat::tga_rle: return detail::encode_tga(image, true);
      case ImageFormat::bmp: return detail::encode_bmp(image);
      case ImageFormat::jpeg: return detail::encode_jpeg(image, jpeg_quality);
      case ImageFormat::hdr:
      case ImageFormat::exr: break;
    }
    throw std::invalid_argument("write_image writes encoded colour; HDR and OpenEXR files are written by write_hdr and write_exr");
  };
  detail::write_file_atomically(bytes(), path);
}

void write_hdr(const FloatImage& image, const fs::path& path) {
  detail::write_file_atomically(detail::encode_hdr(image), path);
}

}  // namespace solidray
