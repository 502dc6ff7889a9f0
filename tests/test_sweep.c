/*
 * Parameter sweeps (sweep.h): --vary arguments and their errors, the grid's
 * order (the last axis fastest), each case's overrides reading back to the
 * values to the last bit, the figures read from a summary.json, the table
 * (shortest round-trip numbers, empty cells, quoted reasons, grid blocks),
 * and the check that a case folder holds the same inputs.
 */
#define _POSIX_C_SOURCE 200809L

#include <crankfilm/config.h>
#include <crankfilm/sweep.h>

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"

static cf_units *units;
static char folder[256];

static const char *path_in(const char *name)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    return path;
}

static void write_file(const char *name, const char *text)
{
    FILE *f = fopen(path_in(name), "w");
    CHECK(f != NULL);
    if (f) {
        fputs(text, f);
        CHECK(fclose(f) == 0);
    }
}

static char *read_file(const char *path)
{
    static char text[65536];
    FILE *f = fopen(path, "r");
    size_t n = 0;
    text[0] = '\0';
    if (f) {
        n = fread(text, 1, sizeof text - 1, f);
        fclose(f);
    }
    text[n] = '\0';
    return text;
}

static void axes(void)
{
    cf_sweep *s = NULL;
    cf_error err;
    CHECK(cf_sweep_create(&s, &err) == CF_OK);
    CHECK(cf_sweep_case_count(s) == 1);
    CHECK(cf_sweep_add_axis(s, units, "bearing.clearance=10um,20um", &err) == CF_OK);
    CHECK(cf_sweep_add_axis(s, units, "bearing.viscosity=1e-3Pa.s..1Pa.s:log:4", &err) == CF_OK);
    CHECK(cf_sweep_add_axis(s, units, "film.model= short , fvm", &err) == CF_OK);
    CHECK(cf_sweep_axis_count(s) == 3);
    CHECK(cf_sweep_case_count(s) == 16);

    const cf_sweep_axis *c = cf_sweep_axis_at(s, 0), *mu = cf_sweep_axis_at(s, 1), *m = cf_sweep_axis_at(s, 2);
    CHECK(c && mu && m && !cf_sweep_axis_at(s, 3));
    if (c && mu && m) {
        CHECK(strcmp(c->name, "bearing.clearance") == 0 && strcmp(c->unit, "m") == 0 && c->count == 2);
        CHECK(!c->logarithmic && mu->logarithmic);
        CHECK(mu->values[0] == 1e-3 && mu->values[1] == 0.01 && mu->values[2] == 0.1 && mu->values[3] == 1.0);
        CHECK(m->unit == NULL && m->values == NULL && m->count == 2);
        CHECK(strcmp(m->texts[0], "short") == 0 && strcmp(m->texts[1], "fvm") == 0);
        CHECK(strcmp(mu->origins[1], "--vary bearing.viscosity=0.01 Pa.s") == 0);

        /* Case 13 (0-based): 13 = 1*8 + 2*2 + 1: clearance 20 um, 0.1 Pa.s, fvm. */
        size_t index[3];
        cf_sweep_case_indices(s, 13, index);
        CHECK(index[0] == 1 && index[1] == 2 && index[2] == 1);
        cf_override o[3];
        cf_sweep_case_overrides(s, 13, o);
        CHECK(strcmp(o[0].section, "bearing") == 0 && strcmp(o[0].key, "clearance") == 0);
        CHECK(strcmp(o[2].value, "fvm") == 0 && strcmp(o[2].origin, "--vary film.model=fvm") == 0);
        /* The override's text reads back to the value, bit for bit. */
        double back = 0;
        CHECK(cf_units_parse(units, o[0].value, "m", &back, &err) == CF_OK && back == c->values[1]);
        CHECK(cf_units_parse(units, o[1].value, "Pa.s", &back, &err) == CF_OK && back == mu->values[2]);
    }
    cf_sweep_free(s);
}

static void axis_errors(void)
{
    static const struct {
        const char *spec;
        cf_status status;
        const char *needle;
    } bad[] = {
        {"bearing.clearance", CF_ERR_INVALID, "--vary bearing.clearance: expected SECTION.KEY=VALUES"},
        {"clearance=1um", CF_ERR_INVALID, "--vary clearance=1um: expected SECTION.KEY=VALUES"},
        {"bearing.=1um", CF_ERR_INVALID, "expected SECTION.KEY=VALUES"},
        {"a.b.c=1", CF_ERR_INVALID, "expected SECTION.KEY=VALUES"},
        {"bearing.clearance=", CF_ERR_INVALID, "expected values after '='"},
        {"bearing.clearence=1um", CF_ERR_CONFIG, "--vary bearing.clearence=1um: [bearing] unknown key 'clearence' "
                                                 "(did you mean 'clearance'?)"},
        {"baring.clearance=1um", CF_ERR_CONFIG, "unknown section [baring] (did you mean [bearing]?)"},
        {"bearing.clearance=10um..50um", CF_ERR_INVALID, "--vary bearing.clearance=10um..50um: a range needs"},
        {"bearing.clearance=5kg", CF_ERR_UNITS, "--vary bearing.clearance=5kg: "},
        {"bearing.clearance=1um,,2um", CF_ERR_INVALID, "value 2 of the list is empty"},
        {"film.model=short..fvm:2", CF_ERR_INVALID, "takes words"},
        {"film.model=short,", CF_ERR_INVALID, "value 2 of the list is empty"},
        {"bearing.clearance=1um..2um:200000", CF_ERR_INVALID, "a range of 200000 values"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        cf_sweep *s = NULL;
        cf_error err;
        cf_error_clear(&err);
        CHECK(cf_sweep_create(&s, &err) == CF_OK);
        cf_status st = cf_sweep_add_axis(s, units, bad[i].spec, &err);
        if (st != bad[i].status)
            fprintf(stderr, "  '%s': status %s: %s\n", bad[i].spec, cf_status_name(st), err.message);
        CHECK(st == bad[i].status);
        CHECK_CONTAINS(err.message, bad[i].needle);
        CHECK(cf_sweep_axis_count(s) == 0);
        cf_sweep_free(s);
    }
    /* A key varied twice; a grid too large. */
    cf_sweep *s = NULL;
    cf_error err;
    CHECK(cf_sweep_create(&s, &err) == CF_OK);
    CHECK(cf_sweep_add_axis(s, units, "bearing.viscosity=0.1,0.2", &err) == CF_OK);
    CHECK(cf_sweep_add_axis(s, units, "bearing.viscosity=0.3", &err) == CF_ERR_CONFIG);
    CHECK_CONTAINS(err.message, "bearing.viscosity is varied twice (also by --vary bearing.viscosity=0.1,0.2)");
    CHECK(cf_sweep_add_axis(s, units, "bearing.clearance=1um..2um:1000", &err) == CF_OK);
    CHECK(cf_sweep_add_axis(s, units, "bearing.length=1mm..2mm:100", &err) == CF_ERR_INVALID);
    CHECK_CONTAINS(err.message, "2000 x 100 cases: at most");
    CHECK(cf_sweep_case_count(s) == 2000);
    cf_sweep_free(s);
}

static void summaries_and_table(void)
{
    cf_sweep *s = NULL;
    cf_error err;
    cf_sweep_result r[4];
    CHECK(cf_sweep_create(&s, &err) == CF_OK);
    CHECK(cf_sweep_add_axis(s, units, "bearing.clearance=0.5mm,10", &err) == CF_OK);
    CHECK(cf_sweep_add_axis(s, units, "film.model=short,fvm", &err) == CF_OK);

    /* A completed joint run's summary (the keys the figures come from). */
    write_file("summary.json",
               "{\"status\": \"completed\", \"message\": \"\", \"stop\": {\"revolutions\": 3},"
               " \"steady\": null,"
               " \"results\": {\"film\": {\"h_min\": {\"min_m\": 1.25e-4, \"theta_deg\": 281, \"alpha_deg\": 13.5},"
               "   \"p_max\": {\"peak_Pa\": 1.2e7}}, \"switches\": {\"count\": 2},"
               "   \"drive_torque\": {\"peak\": {\"abs_Nm\": 140.5}}},"
               " \"comparison\": {\"last_revolution\": null,"
               "   \"whole_run\": {\"slider_acceleration\": {\"max_abs_m_s2\": 19419.25}}},"
               " \"ideal\": {\"results\": {\"drive_torque\": {\"peak\": {\"abs_Nm\": 138.5}}}}}");
    CHECK(cf_sweep_read_summary(folder, &r[0], &err) == CF_OK);
    CHECK(r[0].status == CF_CASE_COMPLETED && r[0].reason[0] == '\0');
    size_t nf = cf_sweep_figure_count();
    CHECK(nf > 10 && nf <= CF_SWEEP_MAX_FIGURES && cf_sweep_figure_name(nf) == NULL);
    for (size_t f = 0; f < nf; ++f) {
        const char *name = cf_sweep_figure_name(f);
        double v = r[0].figures[f];
        if (!strcmp(name, "h_min"))
            CHECK(v == 1.25e-4);
        else if (!strcmp(name, "switches"))
            CHECK(v == 2);
        else if (!strcmp(name, "accel_diff_max"))
            CHECK(v == 19419.25); /* the fallback: no last revolution */
        else if (!strcmp(name, "drive_torque_peak_ideal"))
            CHECK(v == 138.5);
        else if (!strcmp(name, "revolutions"))
            CHECK(v == 3);
        else if (!strcmp(name, "steady_converged") || !strcmp(name, "contact_time"))
            CHECK(isnan(v));
    }
    /* A failed run: its message, no figures. */
    write_file("summary.json", "{\"status\": \"failed\", \"message\": \"the pin touched, at 3 deg\","
                               " \"stop\": {\"revolutions\": 0.5}}");
    CHECK(cf_sweep_read_summary(folder, &r[1], &err) == CF_OK);
    CHECK(r[1].status == CF_CASE_FAILED && strcmp(r[1].reason, "the pin touched, at 3 deg") == 0);
    CHECK(isnan(r[1].figures[0]));
    write_file("summary.json", "{\"status\": \"interrupted\", \"message\": \"\"}");
    CHECK(cf_sweep_read_summary(folder, &r[2], &err) == CF_OK && r[2].status == CF_CASE_INTERRUPTED);
    write_file("summary.json", "not json");
    CHECK(cf_sweep_read_summary(folder, &r[3], &err) == CF_ERR_IO && r[3].status == CF_CASE_NOT_RUN);
    unlink(path_in("summary.json"));
    CHECK(cf_sweep_read_summary(folder, &r[3], &err) == CF_ERR_IO);
    snprintf(r[3].reason, sizeof r[3].reason, "say \"no\"");
    r[3].status = CF_CASE_INVALID;

    CHECK(cf_sweep_write_table(s, r, -1, folder, "sweep.csv", &err) == CF_OK);
    const char *t = read_file(path_in("sweep.csv"));
    const char *header = "case [1],bearing.clearance [m],film.model [text],status [text],revolutions [1],";
    CHECK(strncmp(t, header, strlen(header)) == 0);
    CHECK_CONTAINS(t, ",reason [text]\n1,0.0005,short,completed,3,,0.000125,281,13.5,");
    CHECK_CONTAINS(t, "\n2,0.0005,fvm,failed,,");
    CHECK_CONTAINS(t, ",\"the pin touched, at 3 deg\"\n3,10,short,interrupted,");
    CHECK_CONTAINS(t, ",\"say \"\"no\"\"\"\n");
    CHECK(strstr(t, "nan") == NULL && strstr(t, "e+01") == NULL);
    /* Grid blocks on the first axis. */
    CHECK(cf_sweep_write_table(s, r, 0, folder, "map.csv", &err) == CF_OK);
    t = read_file(path_in("map.csv"));
    CHECK_CONTAINS(t, "\n\n3,10,");
    CHECK(strstr(t, "\n\n2,") == NULL);
    unlink(path_in("sweep.csv"));
    unlink(path_in("map.csv"));
    cf_sweep_free(s);
}

static void inputs_match(void)
{
    cf_error err;
    cf_case *a = NULL, *b = NULL;
    const char *src = getenv("CRANKFILM_SOURCE_DIR");
    char path[512], dir[300], scratch[300];
    snprintf(path, sizeof path, "%s/examples/case-a.ini", src ? src : ".");
    snprintf(dir, sizeof dir, "%s/case", folder);
    snprintf(scratch, sizeof scratch, "%s/scratch", folder);
    CHECK(mkdir(dir, 0777) == 0 && mkdir(scratch, 0777) == 0);
    cf_override o = {"bearing", "clearance", "0.30000000000000004 mm", NULL};
    CHECK(cf_case_load_with(path, units, &o, 1, &a, &err) == CF_OK);
    o.value = "0.3 mm";
    CHECK(cf_case_load_with(path, units, &o, 1, &b, &err) == CF_OK);
    int match = -1;
    if (a && b) {
        CHECK(cf_sweep_inputs_match(a, dir, scratch, &match, &err) == CF_OK && match == 0); /* nothing there */
        CHECK(cf_case_write_resolved(a, dir, "resolved.ini", &err) == CF_OK);
        CHECK(cf_sweep_inputs_match(a, dir, scratch, &match, &err) == CF_OK && match == 1);
        /* Another origin and file name, the same values: still a match. */
        cf_case *c = NULL;
        CHECK(cf_case_load(path_in("case/resolved.ini"), units, &c, &err) == CF_OK);
        if (c)
            CHECK(cf_sweep_inputs_match(c, dir, scratch, &match, &err) == CF_OK && match == 1);
        cf_case_free(c);
        /* One bit off in one value: not the same inputs. */
        CHECK(a->bearing.clearance != b->bearing.clearance);
        CHECK(cf_sweep_inputs_match(b, dir, scratch, &match, &err) == CF_OK && match == 0);
        CHECK(rmdir(scratch) == 0); /* left empty */
        unlink(path_in("case/resolved.ini"));
        rmdir(dir);
    }
    cf_case_free(a);
    cf_case_free(b);
}

int main(void)
{
    cf_error err;
    const char *tmp = getenv("TMPDIR");
    snprintf(folder, sizeof folder, "%s/crankfilm-sweep-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(folder)) {
        perror("mkdtemp");
        return 1;
    }
    if (cf_units_create(&units, &err) != CF_OK) {
        fprintf(stderr, "cannot create units: %s\n", err.message);
        return 1;
    }
    axes();
    axis_errors();
    summaries_and_table();
    inputs_match();
    cf_units_free(units);
    if (!check_failures)
        rmdir(folder);
    else
        fprintf(stderr, "fixtures left in %s\n", folder);
    return check_finish("test_sweep");
}
