// donut: the B-spline donut editor and its command-line tools.
#include "app/commands.h"
#include "app/editor_command.h"
#include "app/version.h"
#include "engine/base/error.h"
#include "engine/io/net_file.h"
#if DONUT_WITH_OCCT
#include "cad/cad_file.h"
#endif

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdlib>

int main(int argc, char** argv) {
    using namespace donut;
#if DONUT_WITH_OCCT
    installCadNetReader(&readCadFile);  // --net x.step and the editor's Load (loadNet)
#endif
    CLI::App cli{"donut: a bi-cubic B-spline donut editor (OpenGL 4.3 compute)", "donut"};
    cli.require_subcommand(0, 1);
    cli.set_version_flag("--version", "donut " + versionString());
    app::CommandAction chosen;
    app::addExportCommand(cli, chosen);
    app::addRenderCommand(cli, chosen);
    app::EditorOptions editorOptions;
    app::addEditorOptions(cli, editorOptions);
#if DONUT_WITH_REFERENCE
    app::addCheckCommand(cli, chosen);
#endif
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cli.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return cli.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        // One line, like every other error; usage errors exit with 2.
        fmt::print(stderr, "donut: error: {} (see donut --help)\n", e.what());
        return 2;
    }
    // The editor's options are the top level's: given before a subcommand
    // they would be dropped (`donut --net torus check` checked the default
    // donut), so they are refused, naming where the option goes.
    if (const auto chosenCommands = cli.get_subcommands(); !chosenCommands.empty())
        for (const CLI::Option* option : cli.get_options())
            // (One set by its environment variable, DONUT_GL_DEBUG, sets the subcommand's too.)
            if (option->count() > 0 && !(option->get_envname().size() && std::getenv(option->get_envname().c_str()))) {
                const std::string name = option->get_name(), command = chosenCommands.front()->get_name();
                fmt::print(stderr,
                           "donut: error: {} before `{}` is the editor's option, not `{}`'s: write it after the "
                           "command, e.g. donut {} {} ... (see donut {} --help)\n",
                           name, command, command, command, name, command);
                return 2;
            }
    Logger log;
    // No subcommand: the interactive editor.
    if (!chosen) chosen = [&editorOptions](const Logger& l) { return app::runEditor(editorOptions, l); };
    try {
        return chosen(log);
    } catch (const Error& e) {
        log.error(e.what());
        return 1;
    } catch (const std::exception& e) {
        log.error(fmt::format("unexpected failure: {}", e.what()));
        return 1;
    }
}
