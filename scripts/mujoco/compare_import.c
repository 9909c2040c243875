// Checks scripts/mujoco/urdf_to_mjcf.py against MuJoCo's own URDF import: every link body
// of the URDF must have the same place, mass, centre of mass and principal inertia in the
// generated MJCF. (MuJoCo's import welds the URDF's root link, the torso, to the world, as a
// URDF has no floating joint, and keeps the feet's boxes as colliders: it is a check of
// the bodies only, not a scene for the replay.) Optionally writes MuJoCo's own conversion.
//
//   cc -O2 -Wall scripts/mujoco/compare_import.c -lmujoco -lm -o /tmp/mj/compare_import
//   /tmp/mj/compare_import robot_model/eros.urdf /tmp/mj/eros_mj.xml [/tmp/mj/eros_from_urdf.xml]
// Prints one line per body and exits 1 if any differs by more than 1e-9.

#include <math.h>
#include <stdio.h>

#include <mujoco/mujoco.h>

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    fprintf(stderr, "usage: %s ROBOT.urdf SCENE.xml [SAVE_URDF_IMPORT.xml]\n", argv[0]);
    return 2;
  }
  char error[1000] = "";
  mjModel* urdf = mj_loadXML(argv[1], NULL, error, sizeof error);
  if (!urdf) return fprintf(stderr, "compare_import: %s: %s\n", argv[1], error), 1;
  if (argc == 4 && !mj_saveLastXML(argv[3], urdf, error, sizeof error))
    return fprintf(stderr, "compare_import: %s: %s\n", argv[3], error), 1;
  mjModel* scene = mj_loadXML(argv[2], NULL, error, sizeof error);
  if (!scene) return fprintf(stderr, "compare_import: %s: %s\n", argv[2], error), 1;
  int bad = 0;
  for (int i = 1; i < urdf->nbody; ++i) {
    const char* name = mj_id2name(urdf, mjOBJ_BODY, i);
    const int j = mj_name2id(scene, mjOBJ_BODY, name);
    if (j < 0) {
      printf("%-26s missing in the scene\n", name);
      bad = 1;
      continue;
    }
    double diff = fabs(urdf->body_mass[i] - scene->body_mass[j]);
    for (int k = 0; k < 3; ++k)
      diff += fabs(urdf->body_pos[3 * i + k] - scene->body_pos[3 * j + k]) +
              fabs(urdf->body_ipos[3 * i + k] - scene->body_ipos[3 * j + k]) +
              fabs(urdf->body_inertia[3 * i + k] - scene->body_inertia[3 * j + k]);
    for (int k = 0; k < 4; ++k) diff += fabs(urdf->body_quat[4 * i + k] - scene->body_quat[4 * j + k]);
    printf("%-26s mass %.4f kg  |difference| %.3g\n", name, scene->body_mass[j], diff);
    if (diff > 1e-9) bad = 1;
  }
  printf("total mass: scene %.4f kg, URDF import %.4f kg (without the welded root link)\n", mj_getTotalmass(scene),
         mj_getTotalmass(urdf));
  mj_deleteModel(urdf);
  mj_deleteModel(scene);
  return bad;
}
