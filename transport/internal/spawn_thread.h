// Runs process starts on one thread that lives as long as the harness. A
// child's PR_SET_PDEATHSIG fires when the *thread* that started it ends, and
// sweep workers are threads that end with each refinement level: started
// from here, an isolated plugin host ends with the harness and never sooner.
#pragma once

#include <functional>

namespace lblcheck {

// Runs `task` on the lasting spawn thread and waits for it.
void run_on_spawn_thread(const std::function<void()>& task);

}  // namespace lblcheck
