#pragma once
/// Deterministic ODE randomness under threads.
///
/// ODE's QuickStep shuffles constraint rows with dRandInt(), which draws from ONE process-wide
/// seed. With several envs stepped on a thread pool the draws of one env would depend on the
/// others, breaking "same seed -> same trajectory". This library defines dRand/dRandGetSeed/
/// dRandSetSeed with a thread-local state (libode calls them through its PLT, so these
/// definitions take precedence); each env saves and restores its own ODE seed around its step.
namespace humanoid_skills::sim {

/// Sets / reads the calling thread's ODE random state.
void setOdeRandomState(unsigned long state);
unsigned long odeRandomState();
/// True when libode's own dRandInt() draws from the thread-local state above (checked once at
/// start-up; false means the interposition did not take and threads may break determinism).
bool odeRandomIsThreadLocal();

}  // namespace humanoid_skills::sim
