#pragma once
// Background work that must not starve the thread that draws: its parallel loops (TBB's, as
// OpenVDB's voxelization and the ambient occlusion use) run on every core but one.

#include <functional>

namespace skein::scene {

// Runs `work` on the calling thread, with the parallel loops it starts limited to all cores but
// one (at least one). Rethrows what `work` threw.
void runLeavingOneCore(const std::function<void()>& work);

}  // namespace skein::scene
