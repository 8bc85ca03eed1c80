#include "core/fault.hpp"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

namespace gs {
namespace {

struct FaultPlan {
  std::string point;
  std::uint64_t at = 0;  // 0: no fault
  std::uint64_t seen = 0;
  int signal = SIGKILL;
  FaultPlan() {
    const char* env = std::getenv("GRANSEIS_FAULT");
    if (!env) return;
    const char* colon = std::strchr(env, ':');
    if (!colon) return;
    point.assign(env, colon);
    char* end = nullptr;
    at = std::strtoull(colon + 1, &end, 10);
    if (end && *end == ':') {
      const std::string sig = end + 1;
      signal = sig == "INT" ? SIGINT : sig == "TERM" ? SIGTERM : SIGKILL;
    }
  }
};

FaultPlan& plan() {
  static FaultPlan p;
  return p;
}

}  // namespace

void fault_point(const char* point) {
  FaultPlan& p = plan();
  if (p.at == 0 || p.point != point) return;
  if (++p.seen == p.at) std::raise(p.signal);
}

}  // namespace gs
