#include "mmgkit/app/output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>
#include <stdexcept>

namespace mmgkit::app {
namespace {

// Temporary files of the commit in progress, in fixed storage so that the signal handler reads
// them without allocating. A slot is filled before its file exists and cleared after the rename.
constexpr int kMaxTemporaries = 256;
char g_temporaries[kMaxTemporaries][PATH_MAX];
volatile std::sig_atomic_t g_count = 0;

extern "C" void RemoveTemporariesAndReraise(int sig) {
  for (int i = 0; i < g_count; ++i)
    if (g_temporaries[i][0] != '\0') ::unlink(g_temporaries[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void ClearTemporaries() {
  for (int i = 0; i < g_count; ++i) {
    if (g_temporaries[i][0] != '\0') ::unlink(g_temporaries[i]);
    g_temporaries[i][0] = '\0';
  }
  g_count = 0;
}

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  ClearTemporaries();
  throw std::runtime_error(path + ": " + what);
}

std::string Errno() { return std::strerror(errno); }

// Writes all of `content` to the open descriptor; false on a short or failed write.
bool WriteAll(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

struct Target {
  std::string path;       // as given, for messages
  std::string real;       // where it is written (symbolic links followed)
  bool direct = false;    // a device, FIFO or "-": written in place, never replaced
  std::string temporary;  // for a regular target
  mode_t mode = 0644;     // permissions of the written file
  const std::string* content = nullptr;
};

}  // namespace

void InstallOutputCleanup() {
  // A signal the caller ignores (nohup, a background job) stays ignored.
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    struct sigaction old;
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    std::signal(sig, RemoveTemporariesAndReraise);
  }
}

void OutputSet::Add(std::string path, std::string content) {
  files_.emplace_back(std::move(path), std::move(content));
}

namespace {

// The folder part of a path, with its slash ("" for a bare name).
std::string FolderOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// Where a target is really written: a symbolic link is followed (also one whose target does
// not exist yet), so that the link stays a link.
std::string Resolve(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    char buf[PATH_MAX];
    const ssize_t n = ::readlink(p.c_str(), buf, sizeof buf - 1);
    if (n <= 0) return p;
    const std::string to(buf, static_cast<std::size_t>(n));
    p = to[0] == '/' ? to : FolderOf(p) + to;
  }
  return p;
}

// Blocks the cleanup signals while the set is being renamed into place, so that a signal cannot
// leave half of the set renamed.
class BlockSignals {
 public:
  BlockSignals() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&set, sig);
    ::sigprocmask(SIG_BLOCK, &set, &old_);
  }
  ~BlockSignals() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};

}  // namespace

void OutputSet::Commit() const {
  // One commit at a time: the temporaries' table is shared (mmgkit batch commits from threads).
  static std::mutex commit_mutex;
  std::lock_guard<std::mutex> lock(commit_mutex);
  std::vector<Target> targets;
  const mode_t mask = ::umask(0);
  ::umask(mask);
  for (const auto& [path, content] : files_) {
    Target t;
    t.path = path;
    t.content = &content;
    if (path == "-") {
      t.direct = true;
      targets.push_back(t);
      continue;
    }
    t.real = Resolve(path);
    t.mode = 0666 & ~mask;
    struct stat st;
    if (::stat(t.real.c_str(), &st) == 0) {
      if (S_ISDIR(st.st_mode)) Fail(path, "is a directory, cannot write the output there");
      t.direct = !S_ISREG(st.st_mode);
      t.mode = st.st_mode & 07777;  // a replaced file keeps its permissions
    } else if (errno != ENOENT) {
      Fail(path, "cannot write there: " + Errno());
    }
    targets.push_back(t);
  }

  // 1. Every regular target's content into a temporary file beside it, and every direct
  // target opened: whatever can fail before a target is touched fails here.
  ClearTemporaries();
  std::vector<int> direct_fds(targets.size(), -1);
  const auto close_direct = [&] {
    for (int& fd : direct_fds)
      if (fd >= 0) ::close(fd), fd = -1;
  };
  for (std::size_t i = 0; i < targets.size(); ++i) {
    Target& t = targets[i];
    if (t.direct) {
      if (t.path == "-") continue;
      direct_fds[i] = ::open(t.real.c_str(), O_WRONLY | O_NOCTTY);
      if (direct_fds[i] < 0) {
        const std::string why = Errno();
        close_direct();
        Fail(t.path, "cannot open for writing: " + why);
      }
      continue;
    }
    if (g_count >= kMaxTemporaries) Fail(t.path, "too many output files in one set");
    const std::size_t slash = t.real.rfind('/');
    const std::string base = slash == std::string::npos ? t.real : t.real.substr(slash + 1);
    t.temporary = FolderOf(t.real) + "." + base + ".mmgkit-XXXXXX";
    if (t.temporary.size() >= PATH_MAX) Fail(t.path, "path too long");
    // The slot counts before the file exists, so a signal in between finds it (unlinking the
    // template name of a file not yet made is harmless).
    char* slot = g_temporaries[g_count];
    std::memcpy(slot, t.temporary.c_str(), t.temporary.size() + 1);
    g_count = g_count + 1;
    const int fd = ::mkstemp(slot);
    if (fd < 0) {
      const std::string why = Errno();
      slot[0] = '\0';
      close_direct();
      Fail(t.path, "cannot create a file in its folder: " + why);
    }
    t.temporary = slot;
    const bool ok = WriteAll(fd, *t.content) && ::fchmod(fd, t.mode) == 0;
    const int saved = errno;
    if (::close(fd) != 0 || !ok) {
      errno = saved;
      const std::string why = Errno();
      close_direct();
      Fail(t.path, "write failed: " + why);
    }
  }
  // 2. The direct targets written (a device cannot be rolled back; its failure still leaves
  // every regular target as it was).
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Target& t = targets[i];
    if (!t.direct || t.path == "-") continue;
    const bool ok = WriteAll(direct_fds[i], *t.content);
    const std::string why = Errno();
    if (!ok) {
      close_direct();
      Fail(t.path, "write failed: " + why);
    }
  }
  close_direct();
  // 3. All renamed into place (each within its folder: atomic), signals held meanwhile.
  {
    const BlockSignals hold;
    for (const Target& t : targets) {
      if (t.direct) continue;
      if (std::rename(t.temporary.c_str(), t.real.c_str()) != 0)
        Fail(t.path,
             "cannot move the finished file into place (files before it in the set were "
             "replaced): " +
                 Errno());
      for (int k = 0; k < g_count; ++k)
        if (t.temporary == g_temporaries[k]) g_temporaries[k][0] = '\0';
    }
    ClearTemporaries();
  }
  for (const Target& t : targets)
    if (t.path == "-") std::cout << *t.content << std::flush;
}

}  // namespace mmgkit::app
