// An effect not listed in the scene's type is not there to ask for.
#include <acto/mechanics.hpp>
int main() {
  acto::Scene<3, acto::Bending> scene({}, acto::Bending{});
  scene.effect<acto::Brownian>();
}
