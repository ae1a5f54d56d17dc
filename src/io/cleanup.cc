#include "io/cleanup.h"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

namespace antenna {

void RemoveOutputTree(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    if (entry.path().filename() == kOutputMarker) continue;
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
  std::error_code ignored;
  fs::remove(fs::path(path) / kOutputMarker, ignored);
  fs::remove_all(path, ignored);
}

bool CleanupRegistry::MakeDirectory(const std::string& path) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (stopped_) return false;
  if (::mkdir(path.c_str(), 0755) != 0) return false;
  paths_.insert(path);
  return true;
}

void CleanupRegistry::RemovePath(const std::string& path) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  paths_.erase(path);
}

void CleanupRegistry::Atomically(const std::function<void()>& step) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  step();
}

void CleanupRegistry::AddLockFile(const std::string& path) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  lock_files_.insert(path);
}

void CleanupRegistry::RemoveLockFile(const std::string& path) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  lock_files_.erase(path);
}

void CleanupRegistry::AddCreatedFolder(const std::string& path) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  created_folders_.push_back(path);
}

void CleanupRegistry::RemoveCreatedFolder(const std::string& path) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  created_folders_.erase(std::remove(created_folders_.begin(), created_folders_.end(), path), created_folders_.end());
}

pid_t CleanupRegistry::SpawnChild(const std::function<pid_t()>& spawn) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (stopped_) return -1;
  const pid_t pid = spawn();
  if (pid > 0) children_.insert(pid);
  return pid;
}

void CleanupRegistry::RemoveChild(pid_t pid) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  children_.erase(pid);
}

void CleanupRegistry::CleanUpAndExit(int signal_number) {
  mutex_.lock();  // held until _exit: nothing is created after the cleanup
  stopped_ = true;
  for (pid_t pid : children_) ::kill(pid, SIGTERM);
  for (pid_t pid : children_) {
    // Up to 1 s for each child to go (it may also be reaped by the thread
    // that started it: waitpid then fails), then SIGKILL.
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid, nullptr, WNOHANG) != 0) break;
      ::usleep(10000);
      if (i == 99) ::kill(pid, SIGKILL);
    }
  }
  for (const std::string& path : paths_) RemoveOutputTree(path);
  for (const std::string& path : lock_files_) ::unlink(path.c_str());
  for (auto it = created_folders_.rbegin(); it != created_folders_.rend(); ++it) ::rmdir(it->c_str());
  const char* name = signal_number == SIGINT ? "SIGINT" : signal_number == SIGTERM ? "SIGTERM" : "SIGHUP";
  std::fprintf(stderr, "antenna: stopped by %s; no partial output was left\n", name);
  std::fflush(stderr);
  ::_exit(128 + signal_number);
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
    registry->commit_mutex().lock();  // a commit in progress finishes first
    registry->CleanUpAndExit(signal_number);
  }).detach();
}

}  // namespace antenna
