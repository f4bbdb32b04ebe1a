// A test's process out of file descriptors: while a DescriptorLimit lives, RLIMIT_NOFILE is
// the lowest free descriptor number, so that the next accept(), socket() or open() fails
// with EMFILE; the limit comes back when it goes.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

namespace pneuma::testing {

class DescriptorLimit {
 public:
  DescriptorLimit() {
    ::getrlimit(RLIMIT_NOFILE, &saved_);
    int lowest = 0;  // the lowest free number (stdin may be closed, so not dup(0))
    while (::fcntl(lowest, F_GETFD) != -1) ++lowest;
    rlimit r = saved_;
    r.rlim_cur = static_cast<rlim_t>(lowest);
    ::setrlimit(RLIMIT_NOFILE, &r);
  }
  ~DescriptorLimit() { ::setrlimit(RLIMIT_NOFILE, &saved_); }
  DescriptorLimit(const DescriptorLimit&) = delete;
  DescriptorLimit& operator=(const DescriptorLimit&) = delete;

 private:
  rlimit saved_{};
};

}  // namespace pneuma::testing
