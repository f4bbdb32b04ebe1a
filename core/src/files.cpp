#include "pneuma/core/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace pneuma {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int e) { return std::strerror(e); }

std::string mib(std::uint64_t bytes) {
  return bytes % (1u << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

// What a path names once links are resolved: an existing file by device and inode, a
// file still to be created by its folder's device and inode and its name.
struct Identity {
  bool exists = false;
  unsigned mode = 0;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string name;  // for a file still to be created
  bool operator==(const Identity& o) const {
    return exists == o.exists && dev == o.dev && ino == o.ino && name == o.name;
  }
};

std::optional<Identity> identity(const std::string& path) {
  struct stat st {};
  Identity id;
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.mode = st.st_mode;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
    return id;
  }
  fs::path p(path);
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  if (::stat(dir.c_str(), &st) != 0) return std::nullopt;
  id.dev = st.st_dev;
  id.ino = st.st_ino;
  id.name = p.filename().string();
  return id;
}

std::string link_target(const std::string& path) {
  std::error_code ec;
  const fs::path t = fs::read_symlink(path, ec);
  return ec ? std::string("?") : t.string();
}

// A link whose target is a device, a pipe or a socket (/dev/stdout): writing through it
// cannot truncate a file.
bool link_to_stream(const std::string& path) {
  struct stat l {}, st {};
  return ::lstat(path.c_str(), &l) == 0 && S_ISLNK(l.st_mode) && ::stat(path.c_str(), &st) == 0 &&
         !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

}  // namespace

const char* file_kind(unsigned mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISREG(mode)) return "a regular file";
  return "a special file";
}

std::string read_regular_file(const std::string& path, std::uint64_t max_bytes, const std::string& what) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused just below
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) throw std::runtime_error("cannot read " + what + " '" + path + "': " + errno_text(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw std::runtime_error("cannot read " + what + " '" + path + "': " + errno_text(e));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error(what + " '" + path + "' is " + file_kind(st.st_mode) + ", not a regular file");
  }
  auto too_large = [&] {
    return std::runtime_error(what + " '" + path + "' is larger than the limit of " + mib(max_bytes));
  };
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw too_large();
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {  // to the end: the file may have grown since fstat
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw std::runtime_error("cannot read " + what + " '" + path + "': " + errno_text(e));
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      ::close(fd);
      throw too_large();
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

std::vector<std::string> check_output_paths(const std::vector<FileRole>& outputs, const std::vector<FileRole>& inputs) {
  std::vector<std::string> errors;
  std::vector<std::pair<Identity, const FileRole*>> seen;
  for (const auto& out : outputs) {
    struct stat l {};
    if (::lstat(out.path.c_str(), &l) == 0 && S_ISLNK(l.st_mode) && !link_to_stream(out.path)) {
      struct stat st {};
      const bool dangling = ::stat(out.path.c_str(), &st) != 0;
      errors.push_back(out.role + " '" + out.path + "' is a symbolic link to " +
                       (dangling ? "a missing file" : std::string(file_kind(st.st_mode))) + " ('" +
                       link_target(out.path) + "'); pneuma does not write through links: give the target's own path");
      continue;
    }
    const auto id = identity(out.path);
    if (!id) {
      errors.push_back(out.role + " '" + out.path + "': its folder does not exist");
      continue;
    }
    if (id->exists && S_ISDIR(id->mode)) {
      errors.push_back(out.role + " '" + out.path + "' is a directory");
      continue;
    }
    if (id->exists && !S_ISREG(id->mode)) continue;  // /dev/null, a terminal, a pipe: nothing to lose
    for (const auto& [other, role] : seen)
      if (other == *id)
        errors.push_back(out.role + " '" + out.path + "' is the same file as " + role->role + " '" + role->path +
                         "'; give each output its own file");
    for (const auto& in : inputs) {
      const auto iid = identity(in.path);
      if (iid && iid->exists && *iid == *id)
        errors.push_back(out.role + " '" + out.path + "' is " + in.role + " '" + in.path +
                         "'; writing it would destroy that input");
    }
    seen.emplace_back(*id, &out);
  }
  return errors;
}

int open_output(const std::string& path, const std::string& what) {
  int flags = O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOCTTY | O_NONBLOCK;
  if (!link_to_stream(path)) flags |= O_NOFOLLOW;
  const int fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0) {
    const int e = errno;
    std::string why = errno_text(e);
    if (e == ELOOP) why = "it is a symbolic link; pneuma does not write through links";
    if (e == ENXIO) why = "it is a FIFO that no process reads";
    throw std::runtime_error("cannot open " + what + " '" + path + "' for writing: " + why);
  }
  // blocking writes from here on (O_NONBLOCK only kept a FIFO's open from waiting)
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

void write_all(int fd, std::string_view data, const std::string& path, const std::string& what) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("cannot write " + what + " '" + path + "': " + errno_text(n < 0 ? errno : EIO));
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

void write_text_file(const std::string& path, std::string_view text, const std::string& what) {
  const int fd = open_output(path, what);
  try {
    write_all(fd, text, path, what);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw std::runtime_error("cannot write " + what + " '" + path + "': " + errno_text(errno));
}

}  // namespace pneuma
