// A crafted shared library named like a plugin, without pneuma's entry point, whose ELF
// constructor leaves a mark: `check` must refuse it without ever running that code.
#include <cstdio>
#include <cstdlib>

__attribute__((constructor)) static void crafted_constructor() {
  if (const char* mark = std::getenv("PNEUMA_CRAFTED_MARK")) {
    if (std::FILE* f = std::fopen(mark, "w")) {
      std::fputs("the crafted constructor ran\n", f);
      std::fclose(f);
    }
  }
}

extern "C" int crafted_function() { return 7; }
