#include "humanoid_skills/sim/ode_random.h"

#include <ode/misc.h>

namespace {
thread_local unsigned long tl_ode_seed = 0;
}

// Same linear congruential generator as ODE's misc.cpp, with a per-thread state.
extern "C" unsigned long dRand() {
  tl_ode_seed = (1664525UL * tl_ode_seed + 1013904223UL) & 0xffffffffUL;
  return tl_ode_seed;
}
extern "C" unsigned long dRandGetSeed() { return tl_ode_seed; }
extern "C" void dRandSetSeed(unsigned long s) { tl_ode_seed = s; }

namespace humanoid_skills::sim {

void setOdeRandomState(unsigned long state) { tl_ode_seed = state; }
unsigned long odeRandomState() { return tl_ode_seed; }

bool odeRandomIsThreadLocal() {
  const unsigned long saved = tl_ode_seed;
  tl_ode_seed = 12345;
  (void)dRandInt(1000);  // libode's function; it must advance our state
  const bool ok = tl_ode_seed != 12345;
  tl_ode_seed = saved;
  return ok;
}

}  // namespace humanoid_skills::sim
