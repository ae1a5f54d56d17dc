#include "io/cleanup.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

namespace antenna {

void CleanupRegistry::AddPath(const std::string& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  paths_.insert(path);
}

void CleanupRegistry::RemovePath(const std::string& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  paths_.erase(path);
}

void CleanupRegistry::AddChild(pid_t pid) {
  std::lock_guard<std::mutex> lock(mutex_);
  children_.insert(pid);
}

void CleanupRegistry::RemoveChild(pid_t pid) {
  std::lock_guard<std::mutex> lock(mutex_);
  children_.erase(pid);
}

void CleanupRegistry::CleanUp() {
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = true;
  for (pid_t pid : children_) ::kill(pid, SIGTERM);
  for (pid_t pid : children_) {
    // Up to 1 s for each child to go, then SIGKILL.
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid, nullptr, WNOHANG) != 0) break;
      ::usleep(10000);
      if (i == 99) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
      }
    }
  }
  children_.clear();
  for (const std::string& path : paths_) {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  paths_.clear();
}

void StartSignalCleanup(CleanupRegistry* registry) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([registry, set] {
    int signal_number = 0;
    if (sigwait(&set, &signal_number) != 0) return;
    std::lock_guard<std::mutex> commit(registry->commit_mutex());
    registry->CleanUp();
    const char* name = signal_number == SIGINT ? "SIGINT" : signal_number == SIGTERM ? "SIGTERM" : "SIGHUP";
    std::fprintf(stderr, "antenna: stopped by %s; no partial output was left\n", name);
    std::fflush(stderr);
    ::_exit(128 + signal_number);
  }).detach();
}

}  // namespace antenna
