#include "skein/scene/background.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <thread>

namespace skein::scene {

void runLeavingOneCore(const std::function<void()>& work) {
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  tbb::task_arena arena(std::max(1, cores - 1));
  arena.execute(work);
}

}  // namespace skein::scene
