// libFuzzer harness: Esso Osaka pond logs (ReadFrtLog), then what mmgkit analyze runs.
#include <cstdint>
#include <optional>

#include "fuzz_common.h"
#include "log_downstream.h"
#include "mmgkit/database/trial_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mmgkit;
  static fuzz::InputFile input("frt");
  const std::string& path = input.Write(data, size);
  std::optional<TimeHistory> th;
  if (!fuzz::Read([&] { th = ReadFrtLog(path); })) return 0;
  fuzz::Downstream([&] { fuzz::AnalyzeLog(*th); });
  return 0;
}
