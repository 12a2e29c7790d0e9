#pragma once
// `fracdem ensemble SCENE --realizations N`: N runs of one scene with seeds
// S, S+1, … (the disorder of each realisation is drawn from its seed), on the
// local cores or across MPI ranks, each in its own folder, then statistics over
// them (ensemble_aggregate.hpp). docs/user-guide.md "Ensembles" is the user's
// side of it; the exit statuses are listed there.

namespace fracdem::runner {

// argv[1] is "ensemble". Returns the process's exit status.
int ensemble_main(int argc, char** argv);

}  // namespace fracdem::runner
