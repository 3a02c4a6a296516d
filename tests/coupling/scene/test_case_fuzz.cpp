// Hostile case files (issue 9): 10 000 mutations of a valid case (truncation, byte flips including
// non-UTF-8 bytes, values swapped for huge/negative/NaN/Inf/wrong-typed ones, unknown sections,
// deleted and duplicated lines). Every one must end in a CaseError (key, value, range) or a
// valid scene whose derived parameters are finite -- never a crash, a hang or another exception.
// Run under AddressSanitizer/UBSan in CI, this also shows the parser is memory-clean.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>
#include <sstream>

#include "coupling/scene/CaseReader.h"
#include "coupling/scene/Derived.h"
#include "coupling/scene/Scene.h"

using namespace ballast::coupling;

namespace {
const std::string kBase = R"([run]
name = "fuzz"
end_time_s = 2.0
[lattice]
velocity_set = "D3Q19"
collision = "regularized"
dx_m = 0.015
target_mach = 0.1
[les]
enabled = true
[fluid]
density_kg_m3 = 1100.0
rheology = "power_law"
consistency_K_Pa_sn = 2.1
flow_index_n = 0.22
viscosity_floor_Pa_s = 0.01
viscosity_cap_Pa_s = 10.0
[domain]
shape = "pipe"
pipe_diameter_m = 0.3
height_m = 2.0
[inlet]
law = "staircase"
step_m_s = 0.05
[output]
vtk_every_s = 0.5
)";

const char* kValues[] = {"1e308", "-1e308", "nan", "inf", "-inf", "0", "-1", "\"text\"", "true",
                         "[1, 2]", "{ a = 1 }", "99999999999999999999", "1e-320", "0.5", "\"D3Q27\"", "\"box\""};

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string mutate(std::mt19937_64& rng) {
  auto L = lines(kBase);
  auto pick = [&](std::size_t n) { return std::size_t(rng() % n); };
  const int rounds = 1 + int(rng() % 3);
  for (int r = 0; r < rounds; ++r) {
    switch (rng() % 6) {
      case 0: {  // replace a value
        auto& l = L[pick(L.size())];
        const auto eq = l.find('=');
        if (eq != std::string::npos) l = l.substr(0, eq + 1) + " " + kValues[pick(std::size(kValues))];
        break;
      }
      case 1: L.erase(L.begin() + std::ptrdiff_t(pick(L.size()))); break;
      case 2: L.insert(L.begin() + std::ptrdiff_t(pick(L.size())), L[pick(L.size())]); break;
      case 3: L.insert(L.begin() + std::ptrdiff_t(pick(L.size())), rng() % 2 ? "[mystery]" : "extra_key = 1"); break;
      default: break;
    }
  }
  std::string s;
  for (const auto& l : L) s += l + "\n";
  switch (rng() % 4) {
    case 0: s.resize(pick(s.size() + 1)); break;                    // truncated
    case 1: s[pick(s.size())] = char(rng() % 256); break;           // byte flip, maybe non-UTF-8
    default: break;
  }
  return s;
}
}  // namespace

TEST(CaseFuzz, TenThousandMutationsEndInAClearErrorOrAValidScene) {
  std::mt19937_64 rng(20261214);
  int valid = 0, refused = 0;
  for (int k = 0; k < 10000; ++k) {
    const std::string text = mutate(rng);
    try {
      auto reader = CaseReader::fromString(text, {}, "fuzz.toml");
      const Scene s = readScene(reader);
      const Derived d = derive(s);
      ASSERT_TRUE(std::isfinite(d.units.dt) && d.units.dt > 0 && std::isfinite(d.tauMin) && d.tauMin > 0.5)
          << "mutation " << k << " accepted with non-finite derived values:\n" << text;
      ++valid;
    } catch (const CaseError& e) {
      ASSERT_GT(std::string(e.what()).size(), 10u) << "mutation " << k;
      ++refused;
    } catch (const std::exception& e) {
      FAIL() << "mutation " << k << " threw a non-CaseError: " << e.what() << "\n" << text;
    }
  }
  std::printf("case fuzz: %d valid, %d refused with a CaseError\n", valid, refused);
  EXPECT_GT(valid, 100);
  EXPECT_GT(refused, 1000);
}
