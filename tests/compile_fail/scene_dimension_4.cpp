// A scene has 2 or 3 dimensions.
#include <acto/mechanics.hpp>
int main() { acto::Scene<4, acto::Bending> scene({}, acto::Bending{}); }
