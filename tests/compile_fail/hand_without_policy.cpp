// A hand's activity must provide act() and validate(): a plain struct is refused.
#include <acto/abp.hpp>
struct NotAnActivity {};
int main() { acto::Hand<NotAnActivity> hand; (void)hand; }
