// Compiles: the valid counterpart of the failing cases.
#include <acto/mechanics.hpp>
int main() {
  acto::Scene<3, acto::Bending, acto::Brownian> scene({}, acto::Bending{}, acto::Brownian{});
  acto::ImplicitEuler integrate({.dt = 0.004});
  integrate.step(scene);
}
