// CPU lists and sched_setaffinity (cpu_affinity.hpp).
#include "weft/harness/bench/cpu_affinity.hpp"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "weft/core/error.hpp"

namespace weft::harness {
namespace {

int parse_cpu(const std::string& text, const std::string& whole) {
  require(!text.empty() && text.size() < 6 && text.find_first_not_of("0123456789") == std::string::npos,
          ErrorCode::invalid_argument, "--cpus '" + whole + "': '" + text + "' is not a CPU number");
  return std::stoi(text);
}

cpu_set_t allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  require(sched_getaffinity(0, sizeof set, &set) == 0, ErrorCode::invalid_argument,
          std::string("sched_getaffinity failed: ") + std::strerror(errno));
  return set;
}

}  // namespace

std::vector<int> parse_cpu_list(const std::string& text) {
  std::vector<int> cpus;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    const std::size_t dash = item.find('-');
    const int first = parse_cpu(item.substr(0, dash), text);
    const int last = dash == std::string::npos ? first : parse_cpu(item.substr(dash + 1), text);
    require(first <= last, ErrorCode::invalid_argument, "--cpus '" + text + "': range " + item + " is backwards");
    for (int cpu = first; cpu <= last; ++cpu) cpus.push_back(cpu);
  }
  require(!cpus.empty(), ErrorCode::invalid_argument, "--cpus '" + text + "' names no CPU");
  std::sort(cpus.begin(), cpus.end());
  cpus.erase(std::unique(cpus.begin(), cpus.end()), cpus.end());

  const long configured = sysconf(_SC_NPROCESSORS_CONF);
  const cpu_set_t allowed = allowed_cpus();
  for (int cpu : cpus) {
    require(cpu < configured && cpu < CPU_SETSIZE, ErrorCode::invalid_argument,
            "--cpus '" + text + "': CPU " + std::to_string(cpu) + " does not exist (this machine has " +
                std::to_string(configured) + ": 0-" + std::to_string(configured - 1) + ")");
    require(CPU_ISSET(cpu, &allowed), ErrorCode::invalid_argument,
            "--cpus '" + text + "': CPU " + std::to_string(cpu) + " is outside this process's allowed set " +
                current_cpus());
  }
  return cpus;
}

// sched_setaffinity pins one thread; every thread already running (an OpenCL runtime may have started some)
// is pinned through /proc/self/task, and threads started later inherit the calling thread's mask.
void pin_to_cpus(const std::vector<int>& cpus) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int cpu : cpus) CPU_SET(cpu, &set);
  require(sched_setaffinity(0, sizeof set, &set) == 0, ErrorCode::invalid_argument,
          std::string("sched_setaffinity failed: ") + std::strerror(errno));
  std::error_code ignored;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ignored)) {
    const pid_t tid = static_cast<pid_t>(std::stol(task.path().filename().string()));
    sched_setaffinity(tid, sizeof set, &set);  // a thread that has exited meanwhile is no failure
  }
}

std::string current_cpus() {
  const cpu_set_t allowed = allowed_cpus();
  std::string list;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (!CPU_ISSET(cpu, &allowed)) continue;
    if (!list.empty()) list += ',';
    list += std::to_string(cpu);
  }
  return list;
}

}  // namespace weft::harness
