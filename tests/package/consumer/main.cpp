// A user's program: a few thermal fibers in the paper's box.
#include <acto/acto.hpp>
#include <iostream>

int main() {
  using namespace acto;
  Scene<3, Bending, Confinement<Box<3>>, Brownian> scene({.medium = {}, .seed = 1}, Bending{},
                                                          Confinement<Box<3>>(Box<3>(2.0), 100.0), Brownian{});
  place_fibers(scene.objects(), 10, FiberParameters{}, Box<3>(2.0), 1);
  ImplicitEuler integrate({.dt = 0.004});
  for (int i = 0; i < 10; ++i) integrate.step(scene);
  if (scene.objects().max_segment_error() > 1e-9) return 1;
  std::cout << "consumer ok: " << scene.objects().num_fibers() << " fibers at t = " << scene.time() << " s\n";
}
