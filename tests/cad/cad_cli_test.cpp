// `donut export --out F.step|.iges` and `--net F.step|.iges` through the real
// binary (no GL: the exact formats write the net itself): what it prints,
// that the file it reads back is the net it wrote, and the refusals, each one
// line with nothing written.
#include "cad/cad_file.h"
#include "tests/app/run_donut.h"
#include "tests/support/scratch_dir.h"

#include "engine/base/atomic_file.h"
#include "engine/surface/net_presets.h"
#include "reference/nurbs_checks.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <filesystem>

using namespace donut;

TEST_CASE("cad cli: export writes STEP and IGES without a GPU, says what they hold, and --net reads them back") {
    const auto dir = test::scratchDir("cad_cli");
    const std::string step = (dir / "torus.step").string(), iges = (dir / "again.IGS").string();
    const auto first = test::runDonut(fmt::format("export --net torus --out '{}'", step));
    INFO(first.output);
    REQUIRE(first.exitCode == 0);
    // The volume printed is the reference's (donut check's exact volume).
    CHECK(first.output == fmt::format("wrote {} (one B-spline face of 12 x 12 poles in a closed shell and a solid of "
                                      "volume {:.10g} mm^3)\n",
                                      step, reference::integrateNurbs(presetNet("torus").value()).volume));
    const auto second = test::runDonut(fmt::format("export --net '{}' --out '{}' --scale 1", step, iges));
    INFO(second.output);
    REQUIRE(second.exitCode == 0);
    CHECK(readCadFile(iges) == presetNet("torus").value());
    const auto open = test::runDonut(fmt::format("export --net sheet --out '{}'", (dir / "sheet.stp").string()));
    CHECK(open.output == fmt::format("wrote {} (one B-spline face of 6 x 6 poles in an open shell)\n",
                                     (dir / "sheet.stp").string()));
}

TEST_CASE("cad cli: refusals are one line, exit 1, and write nothing") {
    const auto dir = test::scratchDir("cad_cli_refused");
    writeFileAtomically((dir / "junk.iges").string(), "not an IGES file\n");
    const std::string out = (dir / "out.step").string();
    const std::vector<std::pair<std::string, std::string>> cases = {
        {fmt::format("export --out '{}' --deflection 0.1", out),
         fmt::format("donut: error: --deflection is for meshes; '{}' holds the exact surface, no mesh\n", out)},
        {fmt::format("export --net '{}' --out '{}'", (dir / "junk.iges").string(), out),
         fmt::format("donut: error: '{}': OpenCASCADE finds no shape in it (an empty IGES file, or not IGES)\n", (dir / "junk.iges").string())},
        {fmt::format("render --net '{}' --out '{}'", (dir / "junk.iges").string(), (dir / "x.png").string()),
         fmt::format("donut: error: '{}': OpenCASCADE finds no shape in it (an empty IGES file, or not IGES)\n", (dir / "junk.iges").string())},
    };
    for (const auto& [arguments, message] : cases) {
        const auto run = test::runDonut(arguments);
        INFO(arguments);
        CHECK(run.exitCode == 1);
        CHECK(run.output == message);
    }
    CHECK_FALSE(std::filesystem::exists(out));
    CHECK_FALSE(std::filesystem::exists(dir / "x.png"));
}
