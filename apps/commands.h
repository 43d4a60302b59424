/* Subcommands of the scansim program. Each returns the process exit code:
 * 0 success, 1 the work failed (solver, I/O), 2 bad usage or bad input. */
#ifndef SCANSIM_APPS_COMMANDS_H
#define SCANSIM_APPS_COMMANDS_H

int cmd_servo(int argc, char **argv); /* scansim servo step|bode ...   (apps/cmd_servo.c) */
int cmd_bg(int argc, char **argv);    /* scansim bg analyze|equations|dot|simulate ... (apps/cmd_bg.c) */
int cmd_run(int argc, char **argv);   /* scansim run SCENE ...          (apps/cmd_run.c) */
int cmd_scene(int argc, char **argv); /* scansim scene keys|default     (apps/cmd_scene.c) */
int cmd_sweep(int argc, char **argv); /* scansim sweep FILE ...         (apps/cmd_sweep.c) */
int cmd_tune(int argc, char **argv);  /* scansim tune FILE ...          (apps/cmd_tune.c) */
/* scansim sweep|tune in the scansim program: becomes scansim-study (apps/study_exec.c), which
 * runs cmd_sweep and cmd_tune; argv[0] is "sweep" or "tune". Returns only on failure (1). */
int cmd_study(int argc, char **argv);
int cmd_render(int argc, char **argv);
int cmd_validate(int argc, char **argv); /* scansim validate [SCENE ...]  (apps/cmd_validate.c) */
int cmd_compare(int argc, char **argv);  /* scansim compare RUN_A RUN_B  (apps/cmd_compare.c) */ /* scansim render RUN_DIR ...    (apps/cmd_render.c) */

#endif
