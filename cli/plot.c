/*
 * `crankfilm plot DIR`: gnuplot scripts in DIR/plots and the PNGs they make.
 *
 * The scripts are plain text a user can edit and rerun: they read
 * ../timeseries.csv by column name (gnuplot's column("x [m]")), so they keep
 * working if columns are added, and the settings they share (terminal,
 * the last revolution) sit in one file, common.gp, that each one loads.
 */
#define _POSIX_C_SOURCE 200809L   /* fork, execvp, waitpid, chdir */

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli.h"
#include "crankfilm/output.h"

/* pngcairo draws anti-aliased lines; the plain png terminal is the fallback
 * for a gnuplot built without cairo. */
static const char common_gp[] =
    "# Settings shared by the crankfilm plot scripts in this folder; each\n"
    "# script loads this file.  Rerun one with: gnuplot slider_position.gp\n"
    "# (from this folder).  Columns are read by their header names.\n"
    "data = '../timeseries.csv'\n"
    "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
    "    set terminal pngcairo size 1000,700\n"
    "} else {\n"
    "    set terminal png size 1000,700\n"
    "}\n"
    "set datafile separator comma\n"
    "set datafile columnheaders\n"
    "set grid\n"
    "set key top right\n"
    "\n"
    "# The last revolution: the last 360 deg of crank travel (all of the run\n"
    "# if it was shorter), shown on a 0-360 deg axis when the run started at\n"
    "# a multiple of 360 deg.\n"
    "stats data using (column('theta_deg [deg]')) nooutput\n"
    "theta_end = STATS_max\n"
    "rev_start = (theta_end - 360 > STATS_min) ? theta_end - 360 : STATS_min\n"
    "rev_offset = 360 * floor((rev_start + 1e-6) / 360)\n"
    "# Crank angle within the last revolution; NaN (not drawn) before it.\n"
    "last_rev(deg) = (deg >= rev_start - 1e-6) ? deg - rev_offset : NaN\n"
    "angle = 'last_rev(column(\"theta_deg [deg]\"))'\n"
    "rev_label = sprintf('crank angle [deg]   (last revolution: %.0f to %.0f deg of crank travel)', rev_start, theta_end)\n"
    "set xrange [rev_start - rev_offset : rev_start - rev_offset + 360]\n"
    "set xtics 45\n";

static const char slider_position_gp[] =
    "load 'common.gp'\n"
    "set output 'slider_position.png'\n"
    "set title 'Slider position'\n"
    "set xlabel rev_label\n"
    "set ylabel 'slider position x [mm]'\n"
    "plot data using (@angle):(1000 * column('x [m]')) with lines lw 2 title 'position'\n";

static const char slider_velocity_gp[] =
    "load 'common.gp'\n"
    "set output 'slider_velocity.png'\n"
    "set title 'Slider velocity'\n"
    "set xlabel rev_label\n"
    "set ylabel 'slider velocity [m/s]'\n"
    "plot data using (@angle):(column('x_dot [m/s]')) with lines lw 2 title 'velocity'\n";

static const char slider_acceleration_gp[] =
    "load 'common.gp'\n"
    "set output 'slider_acceleration.png'\n"
    "set title 'Slider acceleration'\n"
    "set xlabel rev_label\n"
    "set ylabel 'slider acceleration [m/s^2]'\n"
    "plot data using (@angle):(column('x_ddot [m/s^2]')) with lines lw 2 title 'acceleration'\n";

static const char drive_torque_gp[] =
    "load 'common.gp'\n"
    "set output 'drive_torque.png'\n"
    "set title 'Drive torque'\n"
    "set xlabel rev_label\n"
    "set ylabel 'drive torque [N.m]'\n"
    "plot data using (@angle):(column('drive_torque [N.m]')) with lines lw 2 title 'T_{drive}'\n";

/* One panel per joint: both components and the magnitude. */
#define REACTION_PANEL(title, col)                                              \
    "set title '" title "'\n"                                                   \
    "plot data using (@angle):(column('" col "_x [N]')) with lines lw 2 title 'x', \\\n" \
    "     data using (@angle):(column('" col "_y [N]')) with lines lw 2 title 'y', \\\n" \
    "     data using (@angle):(sqrt(column('" col "_x [N]')**2 + column('" col     \
    "_y [N]')**2)) with lines lw 2 dt 2 title '|R|'\n"

static const char reactions_gp[] =
    "load 'common.gp'\n"
    "set output 'reactions.png'\n"
    "set multiplot layout 2,2 title sprintf('Joint reactions, %s', rev_label)\n"
    "set xlabel 'crank angle [deg]'\n"
    "set xtics 90\n"
    "set ylabel 'force [N]'\n"
    "set key font ',9'\n"
    REACTION_PANEL("O: frame on crank", "reaction_o")
    REACTION_PANEL("A: crank on rod", "reaction_a")
    REACTION_PANEL("B: rod on slider", "reaction_b")
    "set title 'Guide on slider (normal, +y)'\n"
    "plot data using (@angle):(column('guide_normal [N]')) with lines lw 2 title 'N'\n"
    "unset multiplot\n";

static const char crank_speed_gp[] =
    "load 'common.gp'\n"
    "set output 'crank_speed.png'\n"
    "set title 'Crank speed, whole run'\n"
    "set autoscale x\n"
    "set xtics autofreq\n"
    "set xlabel 't [s]'\n"
    "set key bottom right\n"
    "set ylabel 'crank speed [rpm]'\n"
    "# A constant speed would give gnuplot an empty range: widen it.\n"
    "stats data using (column('omega [rad/s]') * 30 / pi) nooutput name 'W'\n"
    "if (W_max - W_min <= 1e-9 * abs(W_max)) {\n"
    "    set yrange [W_min - 0.01 * abs(W_min) - 1 : W_max + 0.01 * abs(W_max) + 1]\n"
    "}\n"
    "plot data using (column('t [s]')):(column('omega [rad/s]') * 30 / pi) with lines lw 2 title 'omega'\n";

static const struct {
    const char *script;
    const char *text;
    const char *png;        /* NULL: loaded by the others, not run */
} plot_scripts[] = {
    {"common.gp", common_gp, NULL},
    {"slider_position.gp", slider_position_gp, "slider_position.png"},
    {"slider_velocity.gp", slider_velocity_gp, "slider_velocity.png"},
    {"slider_acceleration.gp", slider_acceleration_gp, "slider_acceleration.png"},
    {"drive_torque.gp", drive_torque_gp, "drive_torque.png"},
    {"reactions.gp", reactions_gp, "reactions.png"},
    {"crank_speed.gp", crank_speed_gp, "crank_speed.png"},
};
#define NSCRIPTS (sizeof plot_scripts / sizeof plot_scripts[0])

/* Columns the scripts read; checked up front so that a wrong folder gets
 * one clear message instead of gnuplot's complaints. */
static const char *const needed_columns[] = {
    "t [s]", "theta_deg [deg]", "omega [rad/s]", "x [m]", "x_dot [m/s]",
    "x_ddot [m/s^2]", "drive_torque [N.m]", "reaction_o_x [N]", "reaction_o_y [N]",
    "reaction_a_x [N]", "reaction_a_y [N]", "reaction_b_x [N]", "reaction_b_y [N]",
    "guide_normal [N]",
};

static char *path_join(const char *a, const char *b)
{
    size_t n = strlen(a) + strlen(b) + 2;
    char *s = malloc(n);
    if (s)
        snprintf(s, n, "%s/%s", a, b);
    return s;
}

/* Reads the header line and reports a missing column; 0 if all are there. */
static int check_header(const char *csv_path)
{
    FILE *f = fopen(csv_path, "r");
    if (!f) {
        fprintf(stderr, "crankfilm: cannot read %s: %s (is this a crankfilm run folder?)\n",
                csv_path, strerror(errno));
        return -1;
    }
    char line[4096];
    int ok = fgets(line, sizeof line, f) != NULL;
    long rows = 0;
    int c;
    while (ok && (c = fgetc(f)) != EOF)
        rows += c == '\n';
    fclose(f);
    if (!ok) {
        fprintf(stderr, "crankfilm: %s is empty\n", csv_path);
        return -1;
    }
    line[strcspn(line, "\r\n")] = '\0';
    for (size_t i = 0; i < sizeof needed_columns / sizeof needed_columns[0]; ++i) {
        /* Match whole fields: the name followed by ',' or the end. */
        const char *name = needed_columns[i];
        size_t n = strlen(name);
        int found = 0;
        for (const char *p = line; p && !found; p = strchr(p, ',')) {
            if (*p == ',')
                ++p;
            found = !strncmp(p, name, n) && (p[n] == ',' || p[n] == '\0');
        }
        if (!found) {
            fprintf(stderr, "crankfilm: %s has no column \"%s\"\n", csv_path, name);
            return -1;
        }
    }
    if (rows < 2) {
        fprintf(stderr, "crankfilm: %s has %ld data rows; nothing to plot\n", csv_path,
                rows);
        return -1;
    }
    return 0;
}

/* Runs `gnuplot script` in `folder`.  Returns gnuplot's exit status, 127 if
 * it could not be started, -1 if fork or wait failed. */
static int run_gnuplot(const char *folder, const char *script)
{
    fflush(stdout);
    fflush(stderr);
    pid_t pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        if (chdir(folder) != 0)
            _exit(126);
        execlp("gnuplot", "gnuplot", script, (char *)NULL);
        _exit(127);
    }
    int status;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR)
            return -1;
    }
    if (WIFEXITED(status))
        return WEXITSTATUS(status);
    return -1;
}

int cli_plot(const char *directory, int quiet)
{
    int code = CLI_EXIT_USAGE;
    char *csv = path_join(directory, "timeseries.csv");
    char *plots = path_join(directory, "plots");
    if (!csv || !plots) {
        fprintf(stderr, "crankfilm: out of memory\n");
        goto done;
    }
    if (check_header(csv) != 0)
        goto done;

    cf_error err;
    cf_error_clear(&err);
    if (cf_output_make_directory(plots, &err) != CF_OK) {
        fprintf(stderr, "crankfilm: %s\n", err.message);
        goto done;
    }
    code = CLI_EXIT_RUN_FAILED;
    for (size_t i = 0; i < NSCRIPTS; ++i) {
        cf_atomic_file *f;
        if (cf_atomic_open(plots, plot_scripts[i].script, &f, &err) != CF_OK) {
            fprintf(stderr, "crankfilm: %s\n", err.message);
            goto done;
        }
        if (fputs(plot_scripts[i].text, cf_atomic_stream(f)) == EOF) {
            fprintf(stderr, "crankfilm: writing %s failed: %s\n",
                    cf_atomic_partial_path(f), strerror(errno));
            cf_atomic_discard(f);
            goto done;
        }
        if (cf_atomic_commit(f, &err) != CF_OK) {
            fprintf(stderr, "crankfilm: %s\n", err.message);
            goto done;
        }
    }

    int failures = 0;
    for (size_t i = 0; i < NSCRIPTS; ++i) {
        if (!plot_scripts[i].png)
            continue;
        int rc = run_gnuplot(plots, plot_scripts[i].script);
        if (rc == 127) {
            fprintf(stderr,
                    "crankfilm: gnuplot not found; the scripts are in %s/ "
                    "(install gnuplot, e.g. with scripts/install-deps.sh, and run them there)\n",
                    plots);
            goto done;
        }
        if (rc != 0) {
            fprintf(stderr, "crankfilm: gnuplot failed on %s/%s%s\n", plots,
                    plot_scripts[i].script, rc == 126 ? " (cannot enter the folder)" : "");
            ++failures;
            continue;
        }
        if (!quiet)
            printf("wrote %s/%s\n", plots, plot_scripts[i].png);
    }
    code = failures ? CLI_EXIT_RUN_FAILED : CLI_EXIT_OK;
    if (fflush(stdout) != 0 && code == CLI_EXIT_OK)
        code = CLI_EXIT_RUN_FAILED;

done:
    free(csv);
    free(plots);
    return code;
}
