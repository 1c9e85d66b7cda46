// libFuzzer harness: study files (ParseStudyFile), then what `mmgkit batch` computes from one
// before it runs anything: the run count and the parameters of the first, middle and last runs
// (the draws: a truncated normal's rejection loop must end, a von Mises draw must be finite).
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "apps/batch.h"
#include "fuzz_common.h"
#include "mmgkit/database/study_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mmgkit;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::optional<Study> study;
  if (!fuzz::Read([&] { study = ParseStudyFile(text, MMGKIT_DATA_DIR "/studies/fuzz.yaml"); }))
    return 0;
  const long n = app::cli::StudyRunCount(*study);
  if (n < 1) fuzz::Finding("StudyRunCount", "a count", std::to_string(n).c_str());
  for (long run : {0L, n / 2, n - 1})
    for (double v : app::cli::StudyRunParameters(*study, run))
      if (!std::isfinite(v)) fuzz::Finding("StudyRunParameters", "a value", "not finite");
  return 0;
}
