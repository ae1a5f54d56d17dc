#include "io/plots.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/cleanup.h"

extern char** environ;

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
     << "set xlabel 'time [s]'\nset format y '%g'\nset autoscale xfix\n";
  const std::string data = Quote(csv_name);
  for (const PlotSpec& p : plots) {
    std::ostringstream cmd;
    cmd << "plot ";
    for (size_t i = 0; i < p.series.size(); ++i) {
      const PlotSeries& s = p.series[i];
      cmd << (i ? ", " : "") << data << " every ::1 using 1:($" << s.column << "*" << s.scale
          << ") with lines lw 1.5 " << (s.dashed ? "dt 2 " : "") << "title " << Quote(s.label);
    }
    for (const char* ext : {"png", "svg"}) {
      gp << (std::string(ext) == "png" ? "set terminal pngcairo noenhanced size 1000,560 font 'sans,10'\n"
                                       : "set terminal svg noenhanced size 1000,560 font 'sans,10'\n");
      gp << "set output " << Quote(p.stem + "." + ext) << "\n";
      gp << "set title " << Quote(title_prefix + ": " + p.title) << "\n";
      gp << "set ylabel " << Quote(p.ylabel) << "\n" << cmd.str() << "\nunset output\n";
    }
  }
  gp << "exit\n";
  return gp.str();
}

}  // namespace

void RenderPlots(const std::string& directory, const std::string& csv_name, const std::string& title_prefix,
                 const std::vector<PlotSpec>& plots, CleanupRegistry* cleanup) {
  const std::string script = Script(csv_name, title_prefix, plots);
  const std::string log = "gnuplot.log";
  int in[2];
  if (::pipe2(in, O_CLOEXEC) != 0) throw std::runtime_error(std::string("gnuplot: pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, directory.c_str());
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGHUP);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  char arg0[] = "gnuplot";
  char* argv[] = {arg0, nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(in[0]);
  if (spawned != 0) {
    ::close(in[1]);
    throw std::runtime_error(std::string("cannot start gnuplot: ") + std::strerror(spawned));
  }
  if (cleanup) cleanup->AddChild(pid);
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
