// libFuzzer target over the problem loader: ParseProblem (the text of a
// problem file) and --set overrides. Lines "#--set path=value" of the input
// are passed as overrides too, so the corpus reaches both. Any exception
// other than ProblemError is a bug (the loader must classify every bad
// input); so is any sanitizer report. scripts/fuzz.sh builds and runs it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kinds/problem.h"
#include "io/yaml_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if (text.compare(start, 7, "#--set ") == 0) overrides.push_back(text.substr(start + 7, end - start - 7));
    start = end + 1;
  }
  try {
    const antenna::Problem p = antenna::ParseProblem(text, "fuzz.yaml", overrides);
    (void)p.kind();
  } catch (const antenna::ProblemError&) {
  }
  return 0;
}
