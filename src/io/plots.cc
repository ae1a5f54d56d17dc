#include "io/plots.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

void RenderPlots(const std::string& directory, const std::string& csv_name, const std::string& title_prefix,
                 const std::vector<PlotSpec>& plots, CleanupRegistry* cleanup) {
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
  // A broken pipe (gnuplot gone) shows as a write error, not as SIGPIPE.
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  size_t off = 0;
  while (off < script.size()) {
    const ssize_t w = ::write(in[1], script.data() + off, script.size() - off);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) break;
    off += static_cast<size_t>(w);
  }
  ::close(in[1]);
  struct timespec zero {0, 0};
  while (sigtimedwait(&pipe_set, nullptr, &zero) > 0) {
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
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
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    throw std::runtime_error("cannot start gnuplot (" + exe + "): " + first);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("gnuplot failed (" + std::to_string(status) + "): " + first);
  }
  for (const PlotSpec& p : plots) {
    for (const char* ext : {".png", ".svg"}) {
      if (!fs::exists(fs::path(directory) / (p.stem + ext))) {
        throw std::runtime_error("gnuplot did not write " + p.stem + ext + ": " + first);
      }
    }
  }
}

}  // namespace antenna
