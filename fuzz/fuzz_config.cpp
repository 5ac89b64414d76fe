// libFuzzer target: the config loader must turn any text into either a
// loaded config or a ConfigError — never a crash, hang or other exception.
#include "libdem/core/config.hpp"

#include <cstdint>
#include <string>

namespace {
struct Item {
  std::string name;
  double value = 0;
};
struct Any {
  double x = 1.0;
  long long n = 3;
  bool b = false;
  enum class T { one, two } t = T::one;
  std::string p = "f.vtp";
  std::vector<double> v{1.0};
  std::vector<Item> items;
};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using dem::config::Range;
  Any a;
  dem::config::Schema s;
  s.real("a.x", &a.x, "m", "x", Range::greater_than(0));
  s.integer("a.n", &a.n, "n", Range::between(1, 100));
  s.boolean("b", &a.b, "b");
  s.choice("t", &a.t, {{"one", Any::T::one}, {"two", Any::T::two}}, "t");
  s.path("p", &a.p, "p");
  s.real_list("v", &a.v, "m", "v");
  s.list<Item>("items", &a.items, "items", [](dem::config::Schema& is, Item& it) {
    is.text("name", &it.name, "name");
    is.real("value", &it.value, "Pa", "value", Range::at_least(0));
  });
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    s.load_text(text, "fuzz.yaml", {});
    (void)s.resolved_yaml();
  } catch (const dem::ConfigError&) {
  }
  return 0;
}
