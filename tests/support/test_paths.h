#pragma once
// The absolute paths a test reads from and writes to. They are compiled into one generated file
// per test executable (tests/CMakeLists.txt), so that no other translation unit carries a path
// of the checkout in its flags and ccache hits the same objects from a clone in another folder.

namespace skein::testing {

// The test data folder of the source tree (tests/data), absolute.
const char* testDataDir();
// The bundled data folder of the source tree (data/), absolute.
const char* dataDir();
// This test executable's output folder in the build tree (build/<preset>/test_output/<exe>).
const char* testOutputDir();
// The skein executable under test, absolute; defined only in executables declared with EXE.
const char* skeinExe();

}  // namespace skein::testing
