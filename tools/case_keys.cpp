// case_keys: print the declared case-file keys (src/case/case_keys.hpp) as the Markdown tables of
// docs/case-files.md, one per section. tools/case_keys_doc puts them into the page (and, with --check, fails when
// the page differs), so the documentation is generated from the same declarations the reader uses.
//
//   build/tools/case_keys            every section, each table preceded by a line "## section"
//   build/tools/case_keys SECTION    the table of one section
#include <iostream>
#include <string>

#include "case/case_keys.hpp"

namespace {

void print_table(const std::string& section) {
  std::cout << "| key | type | default | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const auto& k : isph::declared_keys())
    if (k.section == section)
      std::cout << "| `" << k.section << "." << k.name << "` | " << k.type << " | " << k.default_value << " | "
                << k.allowed << " | " << k.meaning << " |\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) {
    print_table(argv[1]);
    return 0;
  }
  std::string last;
  for (const auto& k : isph::declared_keys()) {
    if (k.section == last) continue;
    last = k.section;
    std::cout << "## " << last << "\n";
    print_table(last);
  }
  return 0;
}
