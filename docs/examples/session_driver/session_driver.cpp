// Drives a fracdem scene from C++ through the public API (fracdem/session.hpp):
// loads it, steps it, reads a particle column and an observable, writes a
// checkpoint, steps on, then restores the checkpoint into a fresh session and
// steps that one as far: both must end in the same state, bit for bit.
//
//   session_driver SCENE [STEPS] [CHECKPOINT_FILE]
// Exit 0 when the restored session continues bit-identically, 1 if it does not,
// 2 for a scene that does not load (its errors on stderr).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "fracdem/session.hpp"

namespace {

// Every particle column of the session, one after the other.
std::vector<double> state_of(const fracdem::Session& s) {
  std::vector<double> all;
  for (const auto& name : s.particle_column_names()) {
    const auto col = s.particle_column(name);
    all.insert(all.end(), col.begin(), col.end());
  }
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: session_driver SCENE [STEPS] [CHECKPOINT_FILE]\n");
    return 2;
  }
  const std::int64_t steps = argc > 2 ? std::atoll(argv[2]) : 200;
  const std::string checkpoint = argc > 3 ? argv[3] : "session_driver.fdc";
  try {
    const fracdem::CheckedScene scene = fracdem::CheckedScene::from_file(argv[1]);
    fracdem::Session first(scene);
    first.prepare();
    first.step(steps);
    const auto x = first.particle_column("x");
    std::printf("after %lld steps: %zu particles, x[0] = %.17g, stress = %.17g, broken bonds = %zu\n",
                static_cast<long long>(first.step_count()), x.size(), x[0], first.observable("stress"),
                first.breaks().size());
    first.write_checkpoint(checkpoint);
    first.step(steps);
    const std::vector<double> expected = state_of(first);

    fracdem::Session second(scene);
    second.restore(fracdem::read_checkpoint(checkpoint));
    second.step(steps);
    const bool same = state_of(second) == expected && second.breaks().size() == first.breaks().size() &&
                      second.observable("potential_energy") == first.observable("potential_energy");
    std::printf("restored from %s at step %lld and stepped to %lld: %s\n", checkpoint.c_str(),
                static_cast<long long>(second.step_count() - steps), static_cast<long long>(second.step_count()),
                same ? "bit-identical to the uninterrupted session" : "DIFFERENT from the uninterrupted session");
    return same ? 0 : 1;
  } catch (const fracdem::SceneError& e) {
    std::fprintf(stderr, "%s\n%zu errors in %s\n", e.what(), e.issues().size(), e.file().c_str());
    return 2;
  } catch (const std::exception& e) {  // BuildError, CheckpointError, InstabilityError, SessionError
    std::fprintf(stderr, "session_driver: %s\n", e.what());
    return 1;
  }
}
