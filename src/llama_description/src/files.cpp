#include "llama_description/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace llama_description {
namespace {

Status failed(const std::string& path, const std::string& what, int error) {
  return Status::failure(path + ": " + what + ": " + std::strerror(error));
}

}  // namespace

Status refuseNonRegularFile(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return Status::failure(path + ": not a regular file");
  return Status::success();
}

Status writeFileAtomically(const std::string& path, const std::string& content) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    return Status::failure(path + ": not a regular file; refusing to replace it");
  }
  std::vector<char> temp(path.begin(), path.end());
  const std::string suffix = ".tmp.XXXXXX";
  temp.insert(temp.end(), suffix.begin(), suffix.end());
  temp.push_back('\0');
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) return failed(path, "cannot create a file beside it", errno);
  const auto abandon = [&](const std::string& what) {
    const int error = errno;
    ::close(fd);
    ::unlink(temp.data());
    return failed(path, what, error);
  };
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return abandon("write failed");
    done += static_cast<std::size_t>(n);
  }
  // mkstemp's 0600 would hide the output from other users; a new file gets the usual 0644.
  if (::fchmod(fd, 0644) != 0) return abandon("cannot set permissions");
  if (::fsync(fd) != 0) return abandon("write failed");  // a full disk may only show here
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.data());
    return failed(path, "write failed", error);
  }
  if (std::rename(temp.data(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.data());
    return failed(path, "cannot replace", error);
  }
  return Status::success();
}

}  // namespace llama_description
