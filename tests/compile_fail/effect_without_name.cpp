// An effect must say its name (reports and errors name the culprit).
#include <acto/mechanics.hpp>
struct Anonymous {
  template <int Dim>
  void add_force(const acto::Objects<Dim>&, acto::Coordinates&) const {}
};
int main() { acto::Scene<3, Anonymous> scene({}, Anonymous{}); }
