#pragma once
// fracdem's test kit for plugin authors (CMake target fracdem::testing,
// docs/writing-plugins.md "Testing a plugin with the kit"). In a GoogleTest
// program, a few lines check a plugin the way the kernel checks its own:
//
//   #include "fracdem/testing.hpp"
//   namespace ft = fracdem::testing;
//   const std::string scene = ft::lattice_scene(8, 4,
//       "bonds: [{type: my_law, k: 1.0}]\n"
//       "integrator: {type: velocity_verlet, dt: 0.05}\n"
//       "loading: [{type: velocity, group: {x_above: 6.5}, v: [0.01, 0], dofs: x}]\n");
//   TEST(MyLaw, SameOnOneAndTwoThreads) { ft::expect_thread_independent(scene, 200); }
//   TEST(MyLaw, RestartIsSeamless) { ft::expect_restart_identical(scene, 200, 120); }
//   FRACDEM_REFERENCE_CASES(MyLawReference, MY_SOURCE_DIR "/reference")  // one test per case file
//
// Scenes and sessions: fracdem/testing/scene.hpp; frames and comparisons:
// fracdem/testing/frame.hpp; the checks: fracdem/testing/checks.hpp; reference
// cases: fracdem/testing/reference.hpp. Those return what they find as text;
// the expect_* functions here report it as GoogleTest failures at the caller's line.

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <functional>
#include <source_location>
#include <string>
#include <vector>

#include "fracdem/testing/checks.hpp"
#include "fracdem/testing/frame.hpp"
#include "fracdem/testing/reference.hpp"
#include "fracdem/testing/scene.hpp"

namespace fracdem::testing {

// One non-fatal failure per line of `found`, located at `where`.
inline void report(const std::vector<std::string>& found, const std::source_location& where) {
  for (const auto& line : found) ADD_FAILURE_AT(where.file_name(), static_cast<int>(where.line())) << line;
}

// The run does not depend on the number of threads (checks.hpp, thread_differences).
inline void expect_thread_independent(const std::string& scene_text, std::int64_t steps,
                                      const CheckOptions& options = {},
                                      const std::source_location where = std::source_location::current()) {
  report(thread_differences(scene_text, steps, options), where);
}

// A restart from a checkpoint after at_step steps continues bit for bit (checks.hpp, restart_differences).
inline void expect_restart_identical(const std::string& scene_text, std::int64_t steps, std::int64_t at_step,
                                     const CheckOptions& options = {},
                                     const std::source_location where = std::source_location::current()) {
  report(restart_differences(scene_text, steps, at_step, options), where);
}

// Two lists of frames are the same bit for bit.
inline void expect_identical(const std::vector<Frame>& a, const std::vector<Frame>& b, const std::string& what,
                             const std::source_location where = std::source_location::current()) {
  report(differences(a, b, what), where);
}

// A replay matches the case's reference within its tolerance.
inline void expect_matches_reference(const Case& c, const std::vector<Frame>& got,
                                     const std::source_location where = std::source_location::current()) {
  report(reference_differences(c, got), where);
}

// The whole check of a reference case (reference.hpp, check_case); in
// generate mode (FRACDEM_REFERENCE_GENERATE=1) it writes the reference first.
inline void expect_reference_case(const std::string& path,
                                  const std::source_location where = std::source_location::current()) {
  report(check_case(path), where);
}

// The messages of the GoogleTest failures `body` raises, intercepted: they do
// not fail the running test. For tests that show a check does fail:
//   EXPECT_FALSE(ft::failures_of([&] { ft::expect_restart_identical(scene, 40, 20); }).empty());
inline std::vector<std::string> failures_of(const std::function<void()>& body) {
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter intercept(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    body();
  }
  std::vector<std::string> out;
  for (int k = 0; k < results.size(); ++k) out.emplace_back(results.GetTestPartResult(k).message());
  return out;
}

}  // namespace fracdem::testing

// One test per case file under FOLDER (and its subfolders), named
// SUITE.Replays/<case>: FRACDEM_REFERENCE_CASES(MyLawReference, "/path/to/reference")
// Run the program once with FRACDEM_REFERENCE_GENERATE=1 to write the references.
#define FRACDEM_REFERENCE_CASES(SUITE, FOLDER)                                                          \
  class SUITE : public ::testing::TestWithParam<std::string> {};                                       \
  TEST_P(SUITE, Replays) { ::fracdem::testing::expect_reference_case(GetParam()); }                    \
  INSTANTIATE_TEST_SUITE_P(Cases, SUITE, ::testing::ValuesIn(::fracdem::testing::case_files(FOLDER)),  \
                           [](const ::testing::TestParamInfo<std::string>& info) {                     \
                             return ::fracdem::testing::case_test_name(info.param);                   \
                           })
