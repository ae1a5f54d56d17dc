#include "io/plots.h"

#include <fcntl.h>
#include <signal.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/run_control.h"
#include "io/cleanup.h"

namespace antenna {
namespace {

// A gnuplot string literal: single quotes, '' for a quote.
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "''";
    } else if (static_cast<unsigned char>(c) >= 0x20) {
      out += c;
    }
  }
  return out + "'";
}

std::string Script(const std::string& csv_name, const std::string& title_prefix, const std::vector<PlotSpec>& plots) {
  std::ostringstream gp;
  gp << "set datafile separator ','\nset grid\nset key outside bottom center horizontal\n"
     << "set format y '%g'\nset autoscale xfix\n";
  for (const PlotSpec& p : plots) {
    const std::string data = Quote(p.csv.empty() ? csv_name : p.csv);
    std::ostringstream cmd;
    cmd << (p.log_x ? "set logscale x\n" : "unset logscale x\n");
    cmd << (p.log_y ? "set logscale y\n" : "unset logscale y\n");
    if (p.parametric) {
      cmd << "set size ratio -1\nset xrange [" << p.x_min << ":" << p.x_max << "]\nset yrange [" << p.y_min << ":"
          << p.y_max << "]\n";
    } else {
      cmd << "set size noratio\nset autoscale x\nset autoscale xfix\nset autoscale y\n";
    }
    cmd << "plot ";
    for (size_t i = 0; i < p.series.size(); ++i) {
      const PlotSeries& s = p.series[i];
      cmd << (i ? ", " : "") << data << " every ::1 using " << p.x_column << ":($" << s.column << "*" << s.scale
          << ") with " << (s.steps ? "histeps" : "lines") << " lw 1.5 " << (s.dashed ? "dt 2 " : "") << "title "
          << Quote(s.label);
    }
    for (const char* ext : {"png", "svg"}) {
      gp << (std::string(ext) == "png" ? "set terminal pngcairo noenhanced size 1000,560 font 'sans,10'\n"
                                       : "set terminal svg noenhanced size 1000,560 font 'sans,10'\n");
      gp << "set output " << Quote(p.stem + "." + ext) << "\n";
      gp << "set title " << Quote(title_prefix + ": " + p.title) << "\n";
      gp << "set xlabel " << Quote(p.xlabel) << "\nset ylabel " << Quote(p.ylabel) << "\n" << cmd.str()
         << "\nunset output\n";
    }
  }
  gp << "exit\n";
  return gp.str();
}

}  // namespace

// The gnuplot executable on PATH ("" if none).
std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

namespace {

// Reads the whole of a small file ("" if it cannot be read).
std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Why the plot file `path` is not whole ("" if it is): a PNG ends with its
// IEND chunk, an SVG with its closing tag; each is flushed to the disk
// (a full disk may only show at fsync).
std::string IncompletePlot(const std::string& path, bool png) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "missing";
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) return std::string("cannot be flushed to the disk: ") + std::strerror(errno);
  const std::string content = ReadAll(path);
  if (content.empty()) return "empty";
  if (png) {
    static const char kSignature[] = "\x89PNG\r\n\x1a\n";
    static const char kEnd[] = "IEND\xae\x42\x60\x82";
    if (content.compare(0, 8, kSignature, 8) != 0) return "not a PNG file";
    if (content.size() < 20 || content.compare(content.size() - 8, 8, kEnd, 8) != 0) {
      return "cut off after " + std::to_string(content.size()) + " bytes (no IEND chunk)";
    }
    return "";
  }
  const std::size_t last = content.find_last_not_of(" \t\r\n");
  if (last == std::string::npos || last < 5 || content.compare(last - 5, 6, "</svg>") != 0) {
    return "cut off after " + std::to_string(content.size()) + " bytes (no closing </svg>)";
  }
  return "";
}

}  // namespace

void RenderPlots(const std::string& directory, const std::string& csv_name, const std::string& title_prefix,
                 const std::vector<PlotSpec>& plots, CleanupRegistry* cleanup, double time_left_s) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      std::isfinite(time_left_s)
          ? Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_left_s))
          : Clock::time_point::max();
  const std::string script = Script(csv_name, title_prefix, plots);
  const std::string log = "gnuplot.log";
  const std::string exe = FindOnPath("gnuplot");
  if (exe.empty()) throw std::runtime_error("cannot start gnuplot: not found on PATH");
  int in[2];
  if (::pipe2(in, O_CLOEXEC) != 0) throw std::runtime_error(std::string("gnuplot: pipe: ") + std::strerror(errno));
  const std::string log_path_text = directory + "/" + log;
  const int log_fd = ::open(log_path_text.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    ::close(in[0]);
    ::close(in[1]);
    throw std::runtime_error("cannot write " + log_path_text + ": " + std::strerror(errno));
  }
  // fork + execv, no shell. The child dies with this process
  // (PR_SET_PDEATHSIG), so not even SIGKILL leaves a gnuplot writing into
  // an orphaned staging folder; only async-signal-safe calls before execv.
  const pid_t parent = ::getpid();
  char arg0[] = "gnuplot";
  char* argv[] = {arg0, nullptr};
  const auto spawn = [&]() -> pid_t {
    const pid_t child = ::fork();
    if (child == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);
      sigset_t none;
      sigemptyset(&none);
      ::pthread_sigmask(SIG_SETMASK, &none, nullptr);
      ::signal(SIGPIPE, SIG_DFL);
      if (::dup2(in[0], 0) < 0 || ::dup2(log_fd, 1) < 0 || ::dup2(log_fd, 2) < 0 ||
          ::chdir(directory.c_str()) != 0) {
        ::_exit(127);
      }
      ::execv(exe.c_str(), argv);
      ::_exit(127);
    }
    return child;
  };
  const pid_t pid = cleanup ? cleanup->SpawnChild(spawn) : spawn();
  ::close(in[0]);
  ::close(log_fd);
  if (pid < 0) {
    ::close(in[1]);
    throw std::runtime_error(cleanup && cleanup->stopped() ? std::string("stopped by a signal")
                                                           : std::string("cannot start gnuplot: fork failed"));
  }
  // The script goes in without blocking (a gnuplot that stops reading must
  // not hang the job past its limit); a broken pipe (gnuplot gone) shows as
  // a write error, SIGPIPE being ignored by the CLI.
  ::fcntl(in[1], F_SETFL, ::fcntl(in[1], F_GETFL) | O_NONBLOCK);
  sigset_t pipe_set, old_set;  // for callers that do not ignore SIGPIPE
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  bool timed_out = false;
  size_t off = 0;
  while (off < script.size()) {
    const ssize_t w = ::write(in[1], script.data() + off, script.size() - off);
    if (w > 0) {
      off += static_cast<size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno == EAGAIN) {
      if (Clock::now() >= deadline) {
        timed_out = true;
        break;
      }
      struct pollfd pfd {in[1], POLLOUT, 0};
      ::poll(&pfd, 1, 20);
      continue;
    }
    break;  // gnuplot is gone: its status says why
  }
  ::close(in[1]);
  struct timespec zero {0, 0};
  while (sigtimedwait(&pipe_set, nullptr, &zero) > 0) {
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  int status = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, timed_out ? 0 : WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) break;
    if (!timed_out && Clock::now() >= deadline) {
      timed_out = true;
      ::kill(pid, SIGKILL);
      continue;
    }
    ::usleep(5000);
  }
  if (cleanup) cleanup->RemoveChild(pid);
  namespace fs = std::filesystem;
  const fs::path log_path = fs::path(directory) / log;
  std::string first;
  {
    std::ifstream log_in(log_path);
    std::getline(log_in, first);
  }
  std::error_code ignored;
  fs::remove(log_path, ignored);
  if (timed_out) {
    for (const PlotSpec& p : plots) {
      for (const char* ext : {".png", ".svg"}) fs::remove(fs::path(directory) / (p.stem + ext), ignored);
    }
    throw TimeLimitReached{};
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    throw std::runtime_error("cannot start gnuplot (" + exe + "): " + first);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("gnuplot failed (" + std::to_string(status) + "): " + first);
  }
  for (const PlotSpec& p : plots) {
    for (const char* ext : {".png", ".svg"}) {
      const std::string why = IncompletePlot((fs::path(directory) / (p.stem + ext)).string(), ext[1] == 'p');
      if (!why.empty()) {
        throw std::runtime_error("gnuplot did not write " + p.stem + ext + " whole (" + why + ")" +
                                 (first.empty() ? std::string() : ": " + first));
      }
    }
  }
}

}  // namespace antenna
