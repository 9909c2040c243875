// End-to-end: the eros binary as a user runs it.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace {

struct Run {
  int exit_code = -1;
  std::string out, err;
};

Run run(const std::string& arguments) {
  char err_path[] = "/tmp/eros_cli_test_XXXXXX";
  const int fd = mkstemp(err_path);
  REQUIRE(fd >= 0);
  close(fd);
  const std::string command = std::string(EROS_BINARY) + " " + arguments + " 2>" + err_path;
  Run r;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  std::stringstream text;
  text << err.rdbuf();
  r.err = text.str();
  std::remove(err_path);
  return r;
}

}  // namespace

TEST_CASE("eros model prints one JSON object with the model") {
  const Run r = run("model");
  REQUIRE(r.exit_code == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["mass_kg"].get<double>() == Approx(3.0).epsilon(0.01));
  CHECK(j["height_m"].get<double>() == Approx(0.6).epsilon(0.02));
  REQUIRE(j["joints"].size() == 18);
  for (const auto& joint : j["joints"]) {
    for (const char* key : {"name", "paper_name", "table1_index", "lower_rad", "upper_rad", "max_torque_nm",
                            "max_speed_rad_s"})
      CHECK(joint.contains(key));
  }
  CHECK(j["sole_sensors"].size() == 8);
  CHECK(j["sole_sensors"][0]["paper_name"] == "Sp_1");
}

TEST_CASE("eros stand prints the standing report") {
  const Run r = run("stand --seconds 2");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["fell"] == false);
  for (const char* key : {"torso_height_min_m", "torso_height_max_m", "sole_force_sum_n", "max_tilt_rad", "wall_ms"})
    CHECK(j[key].is_number());
  CHECK(j["sole_force_sum_n"].get<double>() == Approx(29.43).epsilon(0.05));
}

TEST_CASE("eros bench prints medians and ranges") {
  const Run r = run("bench --repeats 1 --timed-seconds 0.05 --builds 2");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["standing_step_cost"].size() == 4);
  CHECK(j["world_build_teardown_us"]["median"].get<double>() > 0);
  CHECK(j["bytes_per_world"]["median"].get<double>() > 0);
  CHECK((j["bullet_precision"] == "double" || j["bullet_precision"] == "float"));
}

TEST_CASE("every verb has --help") {
  for (const char* verb : {"model", "stand", "bench"}) {
    INFO(verb);
    const Run r = run(std::string(verb) + " --help");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("--help") && Catch::Contains(std::string("eros ") + verb));
  }
  const Run top = run("--help");
  CHECK(top.exit_code == 0);
  CHECK_THAT(top.out, Catch::Contains("stand") && Catch::Contains("bench"));
}

TEST_CASE("bad arguments get a message and exit code 2") {
  const std::pair<const char*, const char*> cases[] = {
      {"stand --seconds abc", "seconds"},
      {"stand --seconds -1", "seconds"},
      {"stand --seconds nan", "seconds"},
      {"stand --physics-step 0", "time_step_s"},
      {"stand --servo magic", "--servo"},
      {"stand --no-such-flag", "no-such-flag"},
      {"stand extra", "unexpected argument 'extra'"},
      {"model --urdf /nonexistent/eros.urdf", "/nonexistent/eros.urdf"},
      {"bench --repeats 0", "repeats"},
      {"fly", "unknown verb 'fly'"},
      {"", "usage"},
  };
  for (const auto& [arguments, expected] : cases) {
    INFO(arguments);
    const Run r = run(arguments);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(expected));
  }
}
