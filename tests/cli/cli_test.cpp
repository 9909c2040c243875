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

TEST_CASE("eros eval prints one walk with every field") {
  char trace_path[] = "/tmp/eros_trace_XXXXXX";
  close(mkstemp(trace_path));
  const Run r = run(std::string("eval --seconds 3 --trace ") + trace_path);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"genome", "fitness", "mean_velocity_mps", "distance_m", "lateral_drift_m", "fell",
                          "fall_time_s", "valid", "reason", "sim_seconds", "wall_ms"})
    CHECK(j.contains(key));
  for (const char* key : {"total", "tilt_pitch", "tilt_roll", "velocity_shortfall", "heading_change"})
    CHECK(j["fitness"][key].is_number());
  CHECK(j["genome"].size() == 7);
  CHECK(j["sim_seconds"].get<double>() == Approx(3.0));
  CHECK(j["cpg"]["oscillates"] == true);
  // The trace: a header, then one line per 2 ms control tick.
  std::ifstream trace(trace_path);
  std::string line;
  int lines = 0;
  nlohmann::json last;
  while (std::getline(trace, line)) {
    last = nlohmann::json::parse(line);
    ++lines;
  }
  std::remove(trace_path);
  CHECK(lines == 1 + 1500);
  for (const char* key : {"t", "torso_position_m", "torso_pitch_rad", "torso_roll_rad", "angular_velocity_rad_s",
                          "sole_force_n", "theta", "target_rad", "angle_rad"})
    CHECK(last.contains(key));
  CHECK(last["theta"].size() == 14);
  CHECK(last["angle_rad"].size() == 18);
}

TEST_CASE("eros eval --sls on traces the 12 gains and the network's error per tick") {
  char trace_path[] = "/tmp/eros_trace_XXXXXX";
  close(mkstemp(trace_path));
  const Run r = run(std::string("eval --seconds 1 --sls on --trace ") + trace_path);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["sls"].is_object());
  CHECK(j["sls"]["final_q"].size() == 12);
  CHECK(j["sls"]["learning_steps"] == 49);
  std::ifstream trace(trace_path);
  std::string line;
  std::getline(trace, line);
  const auto header = nlohmann::json::parse(line);  // the network's initial weights are logged
  REQUIRE(header["sls_initial_weights"].is_object());
  CHECK(header["sls_initial_weights"]["V"].size() == 4);
  CHECK(header["sls_initial_weights"]["V"][0].size() == 12);
  CHECK(header["sls_initial_weights"]["W"].size() == 12);
  int lines = 0;
  while (std::getline(trace, line)) {
    const auto tick = nlohmann::json::parse(line);
    REQUIRE(tick["sls"].is_object());
    CHECK(tick["sls"]["q"].size() == 12);
    CHECK(tick["sls"]["error"].get<double>() >= 0);
    ++lines;
  }
  std::remove(trace_path);
  CHECK(lines == 500);
  CHECK(nlohmann::json::parse(run("eval --seconds 0.2").out)["sls"].is_null());
}

TEST_CASE("eros eval rejects a bad genome, naming the gene") {
  const std::pair<const char*, const char*> cases[] = {
      {"eval --genome 1,2,3", "7 genes"},
      {"eval --genome 1.5,1.5,1.5,nan,1.5,1.5,1.5", "S4"},
      {"eval --genome 1.5,1.5,1.5,1.5,1.5,1.5,9", "S7 = 9 is outside"},
      {"eval --genome 1.5,x,1.5,1.5,1.5,1.5,1.5", "S2"},
      {R"(eval --settings '{"walking":{"nope":1}}')", "walking.nope"},
      {"eval --settings not-json", "not valid JSON"},
      {"eval --sls yes", "--sls: expected 'on' or 'off', got 'yes'"},
      {R"(eval --settings '{"sls":{"enabled":1}}')", "'sls.enabled' must be true or false"},
      {R"(eval --settings '{"sls":{"learning_period_s":-1}}')", "sls.learning_period_s"},
      {R"(eval --settings '{"disturbance":{"push_count":-2}}')", "disturbance.push_count"},
  };
  for (const auto& [arguments, expected] : cases) {
    INFO(arguments);
    const Run r = run(arguments);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(expected));
  }
}

namespace {

std::vector<nlohmann::json> events_without_timing(const std::string& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> out;
  std::string line;
  while (std::getline(in, line)) {
    nlohmann::json e = nlohmann::json::parse(line);
    for (const char* f : {"wall_ms", "wall_s", "evaluations_per_s", "started_utc", "threads", "host_threads"}) e.erase(f);
    out.push_back(e);
  }
  return out;
}

std::string write_small_config(const std::string& dir) {
  const std::string path = dir + "/small.json";
  std::ofstream(path) << R"({"seed": 5, "ga": {"population": 4, "generations": 6}, "episode": {"seconds": 2.0}})";
  return path;
}

// Shell: wait (at most 60 s) until FILE has at least N lines.
std::string wait_for_lines(const std::string& file, int lines) {
  return "for i in $(seq 1200); do [ -f " + file + " ] && [ $(wc -l < " + file + ") -ge " + std::to_string(lines) +
         " ] && break; sleep 0.05; done";
}

std::string make_temp_dir() {
  char dir[] = "/tmp/eros_evolve_test_XXXXXX";
  REQUIRE(mkdtemp(dir) != nullptr);
  return dir;
}

}  // namespace

TEST_CASE("eros evolve killed with SIGKILL resumes to the events of an unbroken run") {
  const std::string dir = make_temp_dir();
  const std::string config = write_small_config(dir);
  REQUIRE(run("evolve --threads 1 --config " + config + " --out " + dir + "/unbroken.jsonl").exit_code == 0);
  const auto reference = events_without_timing(dir + "/unbroken.jsonl");
  REQUIRE(reference.size() == 1 + 4 + 1 + 6 * 2 + 1);
  // Kill it part-way (wherever it is), then resume.
  const std::string killed = dir + "/killed.jsonl";
  // Kill it once it has passed its first checkpoint (wherever it is then), then resume.
  std::system((std::string("(") + EROS_BINARY + " evolve --threads 1 --config " + config + " --out " + killed +
               " 2>/dev/null & pid=$!; " + wait_for_lines(killed, 8) + "; kill -9 $pid; wait $pid) 2>/dev/null")
                  .c_str());
  const Run resumed = run("evolve --resume " + killed);
  CHECK(resumed.exit_code == 0);
  CHECK(events_without_timing(killed) == reference);
}

TEST_CASE("eros evolve on SIGINT finishes the generation, says interrupted, exits non-zero, and resumes") {
  const std::string dir = make_temp_dir();
  const std::string config = write_small_config(dir);
  REQUIRE(run("evolve --threads 2 --config " + config + " --out " + dir + "/unbroken.jsonl").exit_code == 0);
  const std::string path = dir + "/int.jsonl";
  const int status = std::system((std::string("(") + EROS_BINARY + " evolve --threads 2 --config " + config +
                                  " --out " + path + " 2>/dev/null & pid=$!; " + wait_for_lines(path, 8) +
                                  "; kill -INT $pid; wait $pid; exit $?)")
                                     .c_str());
  const auto events = events_without_timing(path);
  REQUIRE(events.size() >= 8);
  if (events.back()["status"] == "interrupted") {  // it was still running when the signal came
    CHECK(WEXITSTATUS(status) == 130);
    CHECK(events.back()["event"] == "done");
  }
  CHECK(run("evolve --resume " + path).exit_code == 0);
  CHECK(events_without_timing(path) == events_without_timing(dir + "/unbroken.jsonl"));
}

TEST_CASE("eros evolve rejects bad arguments") {
  const std::pair<const char*, const char*> cases[] = {
      {"evolve --generations -3", "generations"},
      {"evolve --population 1", "population"},
      {"evolve --offspring 0", "offspring"},
      {"evolve --seed -1", "--seed"},
      {"evolve --sls maybe", "--sls: expected 'on' or 'off'"},
      {"evolve --resume x.jsonl --sls on", "drop --sls"},
      {"evolve --config /nonexistent.json", "/nonexistent.json"},
      {"evolve --resume /nonexistent/run.jsonl", "no checkpoint"},
      {"evolve --resume x.jsonl --seed 3", "drop --seed"},
      {"evolve --out /dev/null", "exists: continue it with --resume"},
  };
  for (const auto& [arguments, expected] : cases) {
    INFO(arguments);
    const Run r = run(arguments);
    CHECK(r.exit_code != 0);
    CHECK_THAT(r.err, Catch::Contains(expected));
  }
}

TEST_CASE("eros bench prints medians and ranges") {
  const Run r = run(
      "bench --repeats 1 --timed-seconds 0.05 --builds 2 --episode-seconds 0.2 --pool-evaluations 2 "
      "--server-evaluations 2");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["standing_step_cost"].size() == 4);
  CHECK(j["world_build_teardown_us"]["median"].get<double>() > 0);
  CHECK(j["bytes_per_world"]["median"].get<double>() > 0);
  CHECK(j["walking_episode"]["wall_ms"]["median"].get<double>() > 0);
  CHECK(j["evaluation_pool"]["ratio"]["median"].get<double>() > 0);
  CHECK(j["server_throughput"]["server_over_in_process"]["median"].get<double>() > 0);
  CHECK((j["bullet_precision"] == "double" || j["bullet_precision"] == "float"));
}

TEST_CASE("every verb has --help") {
  for (const char* verb : {"model", "stand", "eval", "evolve", "serve", "bench"}) {
    INFO(verb);
    const Run r = run(std::string(verb) + " --help");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("--help") && Catch::Contains(std::string("eros ") + verb));
  }
  const Run top = run("--help");
  CHECK(top.exit_code == 0);
  CHECK_THAT(top.out, Catch::Contains("stand") && Catch::Contains("bench") && Catch::Contains("serve"));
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

TEST_CASE("eros serve answers JSON lines on stdin/stdout and exits 0 at the end of its input") {
  const std::string requests = make_temp_dir() + "/requests.jsonl";
  std::ofstream(requests)
      << R"({"type":"evaluate","id":"x","genomes":[[1.5,1.5,1.5,1.5,1.5,1.5,1.5],[1.546,1.23,1.901,1.676,2.158,1.39,1.12]],"settings":{"seconds":0.5}})"
      << '\n'
      << R"({"type":"evaluate","id":"y","genomes":[[1.5,1.5,1.5,1.5,1.5,1.5]]})" << '\n'
      << R"({"type":"status","id":"s"})" << '\n';
  const Run r = run("serve --threads 2 < " + requests);
  REQUIRE(r.exit_code == 0);
  std::stringstream lines(r.out);
  std::string line;
  int results = 0, errors = 0, done = 0, statuses = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j["type"] == "result") {
      ++results;
      CHECK(j["id"] == "x");
      CHECK(j["sim_seconds"].get<double>() == Approx(0.5));
    } else if (j["type"] == "error") {
      ++errors;
      CHECK(j["id"] == "y");
      CHECK_THAT(j["message"].get<std::string>(), Catch::Contains("6 genes"));
    } else if (j["type"] == "batch_done") {
      ++done;
    } else if (j["type"] == "status") {
      ++statuses;
    }
  }
  CHECK(results == 2);
  CHECK(errors == 1);
  CHECK(done == 1);
  CHECK(statuses == 1);
}

TEST_CASE("eros serve on SIGTERM finishes (or with --on-term cancel, cancels) in-flight work and exits 0") {
  const std::string dir = make_temp_dir();
  std::string genomes;
  for (int i = 0; i < 10; ++i) genomes += std::string(i ? "," : "") + "[1.5,1.5,1.5,1.5,1.5,1.5,1.5]";
  const std::string request = R"({"type":"evaluate","id":1,"genomes":[)" + genomes + R"(],"settings":{"seconds":2}})";
  for (const std::string mode : {"finish", "cancel"}) {
    INFO(mode);
    const std::string out = dir + "/" + mode + ".jsonl";
    const int status = std::system(("((echo '" + request + "'; sleep 2) | " + EROS_BINARY +
                                    " serve --threads 2 --on-term " + mode + " > " + out + " 2>/dev/null & pid=$!; " +
                                    wait_for_lines(out, 1) + "; kill -TERM $pid; wait $pid; exit $?)")
                                       .c_str());
    CHECK(WEXITSTATUS(status) == 0);
    std::ifstream in(out);
    std::string line, last;
    while (std::getline(in, line)) last = line;
    const auto done = nlohmann::json::parse(last);
    REQUIRE(done["type"] == "batch_done");
    if (mode == "finish") {
      CHECK(done["completed"] == 10);
    } else {
      CHECK(done["cancelled"].get<int>() > 0);
      CHECK(done["completed"].get<int>() + done["cancelled"].get<int>() == 10);
    }
  }
}

TEST_CASE("eros serve skips a line over 1 MiB with an error and goes on") {
  const std::string requests = make_temp_dir() + "/long.jsonl";
  {
    std::ofstream out(requests);
    out << R"({"type":"evaluate","id":"big","genomes":[)";
    for (int i = 0; i < 40000; ++i) out << (i ? "," : "") << "[1.5,1.5,1.5,1.5,1.5,1.5,1.5]";  // 1.2 MB
    out << "]}\n" << R"({"type":"status","id":"after"})" << '\n';
  }
  const Run r = run("serve --threads 1 < " + requests);
  REQUIRE(r.exit_code == 0);
  std::stringstream lines(r.out);
  std::string first, second;
  std::getline(lines, first);
  std::getline(lines, second);
  CHECK(nlohmann::json::parse(first)["code"] == "line_too_long");
  CHECK(nlohmann::json::parse(second)["id"] == "after");
}

TEST_CASE("eros serve rejects bad options") {
  for (const auto& [arguments, expected] : {std::pair{"serve --listen 70000", "port"},
                                            std::pair{"serve --on-term later", "--on-term"},
                                            std::pair{"serve --max-batch 0", "--max-batch"},
                                            std::pair{"serve --sls maybe", "--sls"}}) {
    INFO(arguments);
    const Run r = run(arguments);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(expected));
  }
}
