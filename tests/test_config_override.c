/*
 * Overrides (config.h, cf_case_load_with): "SECTION.KEY=VALUE" applied as
 * if the key were in the file.  A replaced value and an added key give the
 * same case as the file edited by hand; every check of a file value applies
 * and its message names the override's origin; unknown sections and keys
 * are errors with the file's "did you mean"; the resolved case names the
 * overrides and reads back to the same values; cf_case_key_unit tells a
 * key's SI unit.
 */
#define _POSIX_C_SOURCE 200809L

#include <crankfilm/config.h>

#include <stdlib.h>
#include <unistd.h>

#include "check.h"

static cf_units *units;
static char folder[256];
static int verbose;

static const char *fixture_path(const char *name)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    return path;
}

static void write_file(const char *name, const char *text)
{
    FILE *f = fopen(fixture_path(name), "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs(text, f);
    CHECK(fclose(f) == 0);
}

#define MECHANISM                                                                                         \
    "[mechanism]\n"                                                                                       \
    "crank_length = 50 mm\n"                                                                              \
    "rod_length = 120 mm\n"                                                                               \
    "[crank]\n"                                                                                           \
    "mass = 0.3 kg\n"                                                                                     \
    "cg = 25 mm\n"                                                                                        \
    "inertia = 1e-4 kg.m2\n"                                                                              \
    "[rod]\n"                                                                                             \
    "mass = 0.21 kg\n"                                                                                    \
    "cg = 60 mm\n"                                                                                        \
    "inertia = 2.5e-4 kg.m2\n"                                                                            \
    "[slider]\n"                                                                                          \
    "mass = 0.14 kg\n"                                                                                    \
    "[drive]\n"                                                                                           \
    "type = speed\n"                                                                                      \
    "speed = 5000 rpm\n"
#define JOINT                                                                                             \
    "[joint]\n"                                                                                           \
    "model = hybrid\n"                                                                                    \
    "[bearing]\n"                                                                                         \
    "radius = 9.5 mm\n"                                                                                   \
    "length = 40 mm\n"                                                                                    \
    "clearance = 0.5 mm\n"                                                                                \
    "viscosity = 0.4 Pa.s\n"                                                                              \
    "[film]\n"                                                                                            \
    "model = short\n"                                                                                     \
    "[output]\n"                                                                                          \
    "fields = no\n"

static cf_case *load(const char *name, const cf_override *o, size_t n, cf_error *err)
{
    cf_case *c = NULL;
    cf_error_clear(err);
    cf_status st = cf_case_load_with(fixture_path(name), units, o, n, &c, err);
    if (verbose && st != CF_OK)
        fprintf(stderr, "  %s\n", err->message);
    CHECK((st == CF_OK) == (c != NULL));
    return c;
}

/* A replaced value and an added key: the same case as the edited file. */
static void replace_and_add(void)
{
    cf_error err;
    write_file("base.ini", MECHANISM JOINT);
    write_file("edited.ini", MECHANISM
               "[joint]\nmodel = hybrid\ncritical_eccentricity = 0.8\n"
               "[bearing]\nradius = 9.5 mm\nlength = 40 mm\nclearance = 20 um\nviscosity = 0.4 Pa.s\n"
               "[film]\nmodel = fvm\ngrid = 36x8\n[output]\nfields = no\n[simulation]\nrevolutions = 2\n");
    const cf_override o[] = {
        {"bearing", "clearance", "20 um", "--vary bearing.clearance=20um"},
        {"joint", "critical_eccentricity", " 0.8 ", NULL},
        {"film", "model", "fvm", NULL},
        {"film", "grid", "36x8", NULL},
        {"simulation", "revolutions", "2", NULL},   /* a section the file lacks */
    };
    cf_case *a = load("base.ini", o, sizeof o / sizeof o[0], &err);
    cf_case *b = load("edited.ini", NULL, 0, &err);
    CHECK(a && b);
    if (a && b) {
        CHECK(a->bearing.clearance == b->bearing.clearance);
        CHECK_NEAR(a->bearing.clearance, 20e-6, 1e-18);
        CHECK(a->joint.critical_eccentricity == 0.8);
        CHECK(strcmp(a->film_type->name, "fvm") == 0);
        CHECK(a->film.n_alpha == 36 && a->film.n_z == 8);
        CHECK(a->run.revolutions == 2.0);
        CHECK(a->n_overrides == 5);
        if (a->n_overrides == 5) {
            CHECK_CONTAINS(a->overrides[0], "[bearing] clearance = 20 um (--vary bearing.clearance=20um)");
            CHECK_CONTAINS(a->overrides[4], "simulation.revolutions=2");
        }
        CHECK(b->n_overrides == 0);

        /* The resolved case names the overrides and reads back the same. */
        cf_case *r = NULL;
        CHECK(cf_case_write_resolved(a, folder, "resolved.ini", &err) == CF_OK);
        CHECK(cf_case_load(fixture_path("resolved.ini"), units, &r, &err) == CF_OK);
        if (r) {
            CHECK(r->bearing.clearance == a->bearing.clearance);
            CHECK(r->run.revolutions == 2.0);
            CHECK(strcmp(r->film_type->name, "fvm") == 0);
        }
        cf_case_free(r);
        FILE *f = fopen(fixture_path("resolved.ini"), "r");
        char text[8192] = "";
        if (f) {
            size_t n = fread(text, 1, sizeof text - 1, f);
            text[n] = '\0';
            fclose(f);
        }
        CHECK_CONTAINS(text, "# Override: [bearing] clearance = 20 um (--vary bearing.clearance=20um)");
    }
    cf_case_free(a);
    cf_case_free(b);

    /* No overrides: cf_case_load. */
    cf_case *c = load("base.ini", NULL, 0, &err);
    CHECK(c && c->bearing.clearance == 0.5e-3 && c->n_overrides == 0);
    cf_case_free(c);
}

/* Every check of a file value; the message names the origin. */
static void errors_name_the_origin(void)
{
    cf_error err;
    cf_case *c;
    write_file("base.ini", MECHANISM JOINT);

    /* Range check while reading. */
    cf_override zero = {"bearing", "clearance", "0 um", "--vary bearing.clearance=0 um"};
    c = load("base.ini", &zero, 1, &err);
    CHECK(!c && err.status == CF_ERR_CONFIG);
    CHECK_CONTAINS(err.message, "--vary bearing.clearance=0 um: expected a positive length");
    CHECK(!strstr(err.message, "base.ini"));

    /* Wrong dimension. */
    cf_override kg = {"bearing", "clearance", "5 kg", "--vary bearing.clearance=5kg"};
    c = load("base.ini", &kg, 1, &err);
    CHECK(!c && err.status == CF_ERR_UNITS);
    CHECK_CONTAINS(err.message, "--vary bearing.clearance=5kg: ");

    /* A check of the second pass: clearance above the pin's radius. */
    cf_override big = {"bearing", "clearance", "10 mm", "--vary bearing.clearance=10mm"};
    c = load("base.ini", &big, 1, &err);
    CHECK(!c && err.status == CF_ERR_CONFIG);
    CHECK_CONTAINS(err.message, "--vary bearing.clearance=10mm: expected a radial clearance smaller");

    /* A key the model does not use, added by an override. */
    cf_override sup = {"film", "supply_angle", "0 deg", NULL};
    c = load("base.ini", &sup, 1, &err);
    CHECK(!c && err.status == CF_ERR_CONFIG);
    CHECK_CONTAINS(err.message, "film.supply_angle=0 deg: key 'supply_angle' has no effect");

    /* Both of a pair that excludes the other: the override is the later. */
    write_file("revs.ini", MECHANISM "[simulation]\nrevolutions = 2\n");
    cf_override dur = {"simulation", "duration", "1 s", "--vary simulation.duration=1s"};
    c = load("revs.ini", &dur, 1, &err);
    CHECK(!c);
    CHECK_CONTAINS(err.message, "--vary simulation.duration=1s: give revolutions or duration, not both");

    /* A section an ideal case does not have. */
    write_file("ideal.ini", MECHANISM);
    cf_override bear = {"bearing", "clearance", "10 um", "--vary bearing.clearance=10um"};
    c = load("ideal.ini", &bear, 1, &err);
    CHECK(!c && err.status == CF_ERR_CONFIG);
    CHECK_CONTAINS(err.message, "--vary bearing.clearance=10um: section [bearing] has no effect with [joint] "
                                "model = ideal");

    /* A bad word. */
    cf_override model = {"film", "model", "shrot", "--vary film.model=shrot"};
    c = load("base.ini", &model, 1, &err);
    CHECK(!c);
    CHECK_CONTAINS(err.message, "--vary film.model=shrot: unknown film model 'shrot'");

    /* The same key twice. */
    cf_override twice[] = {{"bearing", "clearance", "10 um", "first"}, {"bearing", "clearance", "20 um", "second"}};
    c = load("base.ini", twice, 2, &err);
    CHECK(!c);
    CHECK_CONTAINS(err.message, "second: [bearing] clearance is overridden twice (also by first)");

    /* The file's own errors still come first, with their line. */
    write_file("broken.ini", MECHANISM "[crank]\n");
    c = load("broken.ini", &zero, 1, &err);
    CHECK(!c);
    CHECK_CONTAINS(err.message, "broken.ini:17:");
}

static void unknown_keys(void)
{
    cf_error err;
    cf_case *c;
    write_file("base.ini", MECHANISM JOINT);

    cf_override sec = {"baring", "clearance", "1 um", "--vary baring.clearance=1um"};
    c = load("base.ini", &sec, 1, &err);
    CHECK(!c && err.status == CF_ERR_CONFIG);
    CHECK_CONTAINS(err.message, "--vary baring.clearance=1um: unknown section [baring] (did you mean [bearing]?)");

    cf_override key = {"bearing", "clearence", "1 um", "--vary bearing.clearence=1um"};
    c = load("base.ini", &key, 1, &err);
    CHECK(!c && err.status == CF_ERR_CONFIG);
    CHECK_CONTAINS(err.message, "--vary bearing.clearence=1um: [bearing] unknown key 'clearence' (did you mean "
                                "'clearance'?)");

    cf_override elsewhere = {"bearing", "revolutions", "3", NULL};
    c = load("base.ini", &elsewhere, 1, &err);
    CHECK(!c);
    CHECK_CONTAINS(err.message, "bearing.revolutions=3: [bearing] unknown key 'revolutions' (it belongs in "
                                "[simulation])");

    /* The key's unit. */
    const char *unit = "x";
    CHECK(cf_case_key_unit("bearing", "clearance", NULL, &unit, &err) == CF_OK);
    CHECK(unit && strcmp(unit, "m") == 0);
    CHECK(cf_case_key_unit("bearing", "viscosity", NULL, &unit, &err) == CF_OK);
    CHECK(unit && strcmp(unit, "Pa.s") == 0);
    CHECK(cf_case_key_unit("simulation", "max_steps", NULL, &unit, &err) == CF_OK);
    CHECK(unit && strcmp(unit, "1") == 0);
    CHECK(cf_case_key_unit("film", "model", NULL, &unit, &err) == CF_OK);
    CHECK(unit == NULL);
    cf_error_clear(&err);
    CHECK(cf_case_key_unit("bearing", "clearence", "--vary bearing.clearence=1um", &unit, &err) == CF_ERR_CONFIG);
    CHECK_CONTAINS(err.message, "--vary bearing.clearence=1um: [bearing] unknown key 'clearence' (did you mean "
                                "'clearance'?)");
    CHECK(cf_case_key_unit("nope", "x", NULL, &unit, &err) == CF_ERR_CONFIG);
    CHECK_CONTAINS(err.message, "nope.x=: unknown section [nope]");
}

int main(void)
{
    cf_error err;
    const char *tmp = getenv("TMPDIR");
    verbose = getenv("CRANKFILM_TEST_VERBOSE") != NULL;
    snprintf(folder, sizeof folder, "%s/crankfilm-override-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(folder)) {
        perror("mkdtemp");
        return 1;
    }
    if (cf_units_create(&units, &err) != CF_OK) {
        fprintf(stderr, "cannot create units: %s\n", err.message);
        return 1;
    }
    replace_and_add();
    errors_name_the_origin();
    unknown_keys();
    cf_units_free(units);
    if (!check_failures) {
        const char *names[] = {"base.ini", "edited.ini", "resolved.ini", "revs.ini", "ideal.ini", "broken.ini"};
        for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i)
            unlink(fixture_path(names[i]));
        rmdir(folder);
    } else {
        fprintf(stderr, "fixtures left in %s\n", folder);
    }
    return check_finish("test_config_override");
}
