// Replays an eros trace's joint targets into MuJoCo: a measuring stick for the physics
// cost per step, outside the build (scripts/mujoco/README.md).
//
// Build (by hand, MuJoCo 2.2.2 from Debian's libmujoco-dev):
//   cc -O2 -Wall scripts/mujoco/replay.c -lmujoco -lm -o /tmp/mj/replay
// Run:
//   /usr/bin/python3 scripts/mujoco/urdf_to_mjcf.py -o /tmp/mj/eros_mj.xml
//   build/eros eval --trace /tmp/mj/trace.jsonl
//   /tmp/mj/replay /tmp/mj/eros_mj.xml /tmp/mj/trace.jsonl
// Instructions per step:
//   valgrind --tool=callgrind --toggle-collect=mj_step /tmp/mj/replay /tmp/mj/eros_mj.xml /tmp/mj/trace.jsonl
// With `--log K` after the two files, every K steps one JSON line of the torso's state
// (and Bullet's torso position from the trace, at the same time) goes to stderr.
//
// What it does: loads the MJCF, reads the whole trace first (header: joint names; one
// line per control tick: `t`, `target_rad`, `angle_rad`, `torso_position_m`, torso tilt),
// places the robot in the first tick's posture (joint angles from `angle_rad`, torso
// centre of mass at `torso_position_m`, torso orientation from the tilt, at rest), then
// for every tick sets the actuators' controls to that tick's `target_rad` (mapped by
// joint name) and calls mj_step once (the trace's ticks are the 2 ms physics steps).
// Only the stepping loop is timed. Prints one JSON line: steps, wall and CPU time per
// step, torso centre-of-mass x at the start and end (and Bullet's, from the trace), the
// fall (eros's criteria: torso below 70 % of its start height or |pitch|, |roll| > 0.7
// rad), and the mean number of contacts and constraint rows per step.

#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <mujoco/mujoco.h>

#define MAX_JOINTS 64

typedef struct {
  double t;
  double target[MAX_JOINTS];
  double angle[MAX_JOINTS];
  double torso[3];
  double pitch, roll, yaw;
} Tick;

static void die(const char* what) {
  fprintf(stderr, "replay: %s\n", what);
  exit(1);
}

// The numbers of the JSON array after "key": (a flat array of numbers); returns how many.
static int array_after(const char* line, const char* key, double* out, int max) {
  char pattern[64];
  snprintf(pattern, sizeof pattern, "\"%s\":[", key);
  const char* p = strstr(line, pattern);
  if (!p) return -1;
  p += strlen(pattern);
  int n = 0;
  while (*p && *p != ']') {
    char* end;
    const double v = strtod(p, &end);
    if (end == p) return -1;
    if (n < max) out[n] = v;
    ++n;
    p = end;
    while (*p == ',' || *p == ' ') ++p;
  }
  return n;
}

static int number_after(const char* line, const char* key, double* out) {
  char pattern[64];
  snprintf(pattern, sizeof pattern, "\"%s\":", key);
  const char* p = strstr(line, pattern);
  if (!p) return 0;
  char* end;
  *out = strtod(p + strlen(pattern), &end);
  return end != p + strlen(pattern);
}

static double seconds(clockid_t clock) {
  struct timespec ts;
  clock_gettime(clock, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

// Torso pitch and roll of eros's sensor (docs/robot.md): R = Rz(yaw)·Ry(pitch)·Rx(roll).
static void tilt_of(const mjtNum* xmat, double* pitch, double* roll) {
  double s = -xmat[6];
  if (s > 1) s = 1;
  if (s < -1) s = -1;
  *pitch = asin(s);
  *roll = atan2(xmat[7], xmat[8]);
}

int main(int argc, char** argv) {
  int log_every = 0;  // --log K: every K steps, one line of torso state on stderr
  if (argc == 5 && strcmp(argv[3], "--log") == 0) log_every = atoi(argv[4]);
  if (!(argc == 3 || (argc == 5 && log_every > 0))) {
    fprintf(stderr, "usage: %s SCENE.xml TRACE.jsonl [--log K]\n", argv[0]);
    return 2;
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(argv[1], NULL, error, sizeof error);
  if (!m) {
    fprintf(stderr, "replay: %s: %s\n", argv[1], error);
    return 1;
  }
  mjData* d = mj_makeData(m);

  // The trace: header (joint names), then one tick per line.
  FILE* f = fopen(argv[2], "r");
  if (!f) die("cannot open the trace");
  char* line = NULL;
  size_t capacity = 0;
  int actuator_of[MAX_JOINTS], joint_of[MAX_JOINTS], njoints = 0;
  Tick* ticks = NULL;
  int nticks = 0, ticks_capacity = 0;
  while (getline(&line, &capacity, f) > 0) {
    if (strstr(line, "\"event\":\"trace_header\"")) {
      const char* p = strstr(line, "\"joints\":[");
      if (!p) die("trace header without joints");
      const char* end = strstr(p, "]");
      for (p = strstr(p, "\"name\":\""); p && p < end; p = strstr(p, "\"name\":\"")) {
        p += strlen("\"name\":\"");
        char name[128];
        int k = 0;
        while (*p && *p != '"' && k < (int)sizeof name - 1) name[k++] = *p++;
        name[k] = 0;
        if (njoints == MAX_JOINTS) die("too many joints");
        actuator_of[njoints] = mj_name2id(m, mjOBJ_ACTUATOR, name);
        joint_of[njoints] = mj_name2id(m, mjOBJ_JOINT, name);
        if (actuator_of[njoints] < 0 || joint_of[njoints] < 0) {
          fprintf(stderr, "replay: no joint and actuator '%s' in the scene\n", name);
          return 1;
        }
        ++njoints;
      }
      continue;
    }
    if (!strstr(line, "\"target_rad\":[")) continue;
    if (njoints == 0) die("a tick before the trace header");
    if (nticks == ticks_capacity) {
      ticks_capacity = ticks_capacity ? 2 * ticks_capacity : 8192;
      ticks = realloc(ticks, sizeof(Tick) * (size_t)ticks_capacity);
      if (!ticks) die("out of memory");
    }
    Tick* tick = &ticks[nticks];
    memset(tick, 0, sizeof *tick);
    if (array_after(line, "target_rad", tick->target, MAX_JOINTS) != njoints ||
        array_after(line, "angle_rad", tick->angle, MAX_JOINTS) != njoints ||
        array_after(line, "torso_position_m", tick->torso, 3) != 3)
      die("a tick without target_rad, angle_rad or torso_position_m of the header's size");
    number_after(line, "t", &tick->t);
    number_after(line, "torso_pitch_rad", &tick->pitch);
    number_after(line, "torso_roll_rad", &tick->roll);
    number_after(line, "torso_yaw_rad", &tick->yaw);
    ++nticks;
  }
  free(line);
  fclose(f);
  if (nticks == 0) die("no ticks in the trace");
  if (njoints != m->nu) fprintf(stderr, "replay: the trace has %d joints, the scene %d actuators\n", njoints, m->nu);

  // Starting posture: the first tick's joint angles and torso pose, at rest.
  const int torso = mj_name2id(m, mjOBJ_BODY, "torso");
  if (torso < 0 || m->body_jntnum[torso] != 1 || m->jnt_type[m->body_jntadr[torso]] != mjJNT_FREE)
    die("the scene needs a body 'torso' with a free joint");
  const int root_q = m->jnt_qposadr[m->body_jntadr[torso]];
  mj_resetData(m, d);
  for (int j = 0; j < njoints; ++j) d->qpos[m->jnt_qposadr[joint_of[j]]] = ticks[0].angle[j];
  // Orientation R = Rz(yaw)·Ry(pitch)·Rx(roll) as a quaternion (w x y z).
  const double hy = ticks[0].yaw / 2, hp = ticks[0].pitch / 2, hr = ticks[0].roll / 2;
  mjtNum* q = d->qpos + root_q + 3;
  q[0] = cos(hr) * cos(hp) * cos(hy) + sin(hr) * sin(hp) * sin(hy);
  q[1] = sin(hr) * cos(hp) * cos(hy) - cos(hr) * sin(hp) * sin(hy);
  q[2] = cos(hr) * sin(hp) * cos(hy) + sin(hr) * cos(hp) * sin(hy);
  q[3] = cos(hr) * cos(hp) * sin(hy) - sin(hr) * sin(hp) * cos(hy);
  // Torso origin such that its centre of mass (xipos) sits at torso_position_m.
  mjtNum rot[9], com_offset[3];
  mju_quat2Mat(rot, q);
  mju_rotVecMat(com_offset, m->body_ipos + 3 * torso, rot);
  for (int k = 0; k < 3; ++k) d->qpos[root_q + k] = ticks[0].torso[k] - com_offset[k];
  for (int j = 0; j < njoints; ++j) d->ctrl[actuator_of[j]] = ticks[0].target[j];
  mj_forward(m, d);
  const double start_x = d->xipos[3 * torso + 0], start_z = d->xipos[3 * torso + 2];

  // The replay: one control tick = one mj_step.
  const double max_tilt_rad = 0.7, fall_height = 0.7;
  int fell_at = -1;
  long contacts = 0, rows = 0, solver_iterations = 0;
  const double wall0 = seconds(CLOCK_MONOTONIC), cpu0 = seconds(CLOCK_PROCESS_CPUTIME_ID);
  for (int i = 0; i < nticks; ++i) {
    for (int j = 0; j < njoints; ++j) d->ctrl[actuator_of[j]] = ticks[i].target[j];
    mj_step(m, d);
    contacts += d->ncon;
    rows += d->nefc;
    solver_iterations += d->solver_iter;
    double pitch, roll;
    tilt_of(d->xmat + 9 * torso, &pitch, &roll);
    if (log_every > 0 && (i + 1) % log_every == 0)
      fprintf(stderr, "{\"t\":%.3f,\"torso_m\":[%.4f,%.4f,%.4f],\"pitch_rad\":%.3f,\"roll_rad\":%.3f,\"ncon\":%d,"
              "\"bullet_torso_m\":[%.4f,%.4f,%.4f]}\n", (i + 1) * m->opt.timestep, d->xipos[3 * torso],
              d->xipos[3 * torso + 1], d->xipos[3 * torso + 2], pitch, roll, d->ncon,
              ticks[i + 1 < nticks ? i + 1 : i].torso[0], ticks[i + 1 < nticks ? i + 1 : i].torso[1],
              ticks[i + 1 < nticks ? i + 1 : i].torso[2]);
    if (fell_at < 0) {
      if (d->xipos[3 * torso + 2] < fall_height * start_z || fabs(pitch) > max_tilt_rad || fabs(roll) > max_tilt_rad)
        fell_at = i;
    }
  }
  const double cpu = seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu0, wall = seconds(CLOCK_MONOTONIC) - wall0;

  const Tick* last = &ticks[nticks - 1];
  double pitch, roll;
  tilt_of(d->xmat + 9 * torso, &pitch, &roll);
  char fall_time[32] = "null";
  if (fell_at >= 0) snprintf(fall_time, sizeof fall_time, "%.3f", (fell_at + 1) * m->opt.timestep);
  const int warnings = d->warning[mjWARN_CNSTRFULL].number + d->warning[mjWARN_CONTACTFULL].number +
                       d->warning[mjWARN_BADQACC].number;
  printf("{\"steps\":%d,\"timestep_s\":%g,\"wall_us_per_step\":%.3f,\"cpu_us_per_step\":%.3f,\"loop_wall_ms\":%.3f,"
         "\"loop_cpu_ms\":%.3f,\"torso_x_start_m\":%.4f,\"torso_x_final_m\":%.4f,\"distance_m\":%.4f,"
         "\"torso_final_m\":[%.4f,%.4f,%.4f],\"final_pitch_rad\":%.3f,\"final_roll_rad\":%.3f,"
         "\"fell\":%s,\"fall_time_s\":%s,\"bullet_distance_m\":%.4f,\"mean_contacts\":%.2f,"
         "\"mean_constraint_rows\":%.2f,\"total_mass_kg\":%.4f,\"nbody\":%d,\"ngeom\":%d,\"nu\":%d,"
         "\"solver\":%d,\"iterations\":%d,\"mean_solver_iterations\":%.2f,\"warnings\":%d}\n",
         nticks, m->opt.timestep, 1e6 * wall / nticks, 1e6 * cpu / nticks, 1e3 * wall, 1e3 * cpu, start_x,
         d->xipos[3 * torso], d->xipos[3 * torso] - start_x, d->xipos[3 * torso], d->xipos[3 * torso + 1],
         d->xipos[3 * torso + 2], pitch, roll, fell_at >= 0 ? "true" : "false", fall_time,
         last->torso[0] - ticks[0].torso[0], (double)contacts / nticks, (double)rows / nticks, mj_getTotalmass(m),
         m->nbody, m->ngeom, m->nu, m->opt.solver, m->opt.iterations, (double)solver_iterations / nticks, warnings);
  free(ticks);
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
