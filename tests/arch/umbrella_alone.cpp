// The umbrella header compiles alone, with nothing included before it, and every
// public type is reachable through it.
#include <gaplan/gaplan.hpp>

int main() {
  gaplan::PedestrianRecording pedestrians;  // suite
  gaplan::Recording run;                    // render: one name, one type
  gaplan::StepContact contact;              // world
  return static_cast<int>(pedestrians.tracks.size() + run.steps.size()) + contact.episodes;
}
