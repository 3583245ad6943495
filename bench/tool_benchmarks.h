#pragma once
// Per-stroke benchmarks of the tools through the session, as the app and replay run them.

namespace skein::bench {

// Registers "Stroke/<tool>/<path>/<samples>" benchmarks: `apply` replays a stroke event,
// `live` feeds it sample by sample to the tool's stroke operation (reading the preview after
// each) and finishes it, as the app does.
void registerToolBenchmarks();

}  // namespace skein::bench
