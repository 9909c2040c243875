#include "robot_model/cpg/sensor_feedback.hpp"

#include <sstream>

#include <catch2/catch.hpp>

using namespace eros::cpg;

TEST_CASE("Table 1 entry by entry, as the paper prints it") {
  // The paper's Table 1 (rows St_1, St_2, Sa_1, Sa_2, Sp_1..Sp_8; columns n = 1..14),
  // written here again independently of the implementation's table.
  const char* rows[kFeedbackChannels] = {
      "1 0 1 0 0 0 0 0 0 0 0 1 1 0",      "0 0 0 0 1 1 0 0 0 0 1 0 0 1",
      "1 0 1 0 0 0 1 1 0 0 0 1 1 0",      "0 0 0 0 1 1 0 0 1 1 1 0 0 1",
      "0 0 1 -1 0 0 0 1 0 -1 0 0 0 0",    "0 0 1 -1 0 0 0 1 0 1 0 0 0 0",
      "0 0 1 -1 0 0 0 -1 0 1 0 0 0 0",    "0 0 1 -1 0 0 0 -1 0 -1 0 0 0 0",
      "1 -1 0 0 0 0 1 0 -1 0 0 0 0 0",    "1 -1 0 0 0 0 1 0 1 0 0 0 0 0",
      "1 -1 0 0 0 0 -1 0 1 0 0 0 0 0",    "1 -1 0 0 0 0 -1 0 -1 0 0 0 0 0"};
  for (int c = 0; c < kFeedbackChannels; ++c) {
    std::istringstream row(rows[c]);
    for (int n = 1; n <= 14; ++n) {
      int expected = 99;
      row >> expected;
      INFO("channel " << c << " joint " << n);
      CHECK(table1_alpha(c, n) == expected);
    }
  }
}

TEST_CASE("Table 1 agrees with the joint reading of docs/paper.md §2") {
  // Every sole sensor of leg A (Sp_1..4) feeds hip-x 3 with +1 and knee 4 with −1; leg B
  // (Sp_5..8) joints 1 and 2. Front sensors push ankle-x up, right-side sensors ankle-y.
  for (int k = 1; k <= 4; ++k) {
    CHECK(table1_alpha(kSp1 + k - 1, 3) == 1);
    CHECK(table1_alpha(kSp1 + k - 1, 4) == -1);
    CHECK(table1_alpha(kSp1 + k + 3, 1) == 1);
    CHECK(table1_alpha(kSp1 + k + 3, 2) == -1);
    const bool front = k <= 2, right = k == 2 || k == 3;
    CHECK(table1_alpha(kSp1 + k - 1, 8) == (front ? 1 : -1));
    CHECK(table1_alpha(kSp1 + k + 3, 7) == (front ? 1 : -1));
    CHECK(table1_alpha(kSp1 + k - 1, 10) == (right ? 1 : -1));
    CHECK(table1_alpha(kSp1 + k + 3, 9) == (right ? 1 : -1));
  }
  // Tilt and angular-velocity channels 1 reach the pitch joints (1, 3, 12, 13), channels 2
  // the roll joints (5, 6, 11, 14); hip-z and elbows are not in the table at all.
  for (int n : {1, 3, 12, 13}) CHECK((table1_alpha(kSt1, n) == 1 && table1_alpha(kSt2, n) == 0));
  for (int n : {5, 6, 11, 14}) CHECK((table1_alpha(kSt2, n) == 1 && table1_alpha(kSt1, n) == 0));
  CHECK_THROWS(table1_alpha(12, 1));
  CHECK_THROWS(table1_alpha(0, 15));
}

TEST_CASE("the Eq. 11 correction sums sensor x gain x alpha") {
  std::array<double, kFeedbackChannels> sensors{}, q{};
  sensors.fill(0);
  q.fill(0.5);
  sensors[kSa1] = 0.2;    // reaches joints 1, 3, 7, 8, 12, 13
  sensors[kSp1 + 4] = 3;  // Sp_5: joint 1 (+1), 2 (−1), 7 (+1), 9 (−1)
  CHECK(eq11_correction(sensors, q, 1) == Approx(0.5 * 0.2 + 0.5 * 3));
  CHECK(eq11_correction(sensors, q, 2) == Approx(-0.5 * 3));
  CHECK(eq11_correction(sensors, q, 8) == Approx(0.5 * 0.2));
  CHECK(eq11_correction(sensors, q, 5) == 0);
}
