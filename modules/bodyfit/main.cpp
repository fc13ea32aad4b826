// bodyfit: the command-line tool. `bodyfit generate MESH --dx DX [options]` fills a CAD surface
// with body-fitted SPH particles; see `bodyfit --help` and README.md in this folder.
#include "cli_options.h"
#include "generate.h"

#include "bodyfit_error.h"

#include <exception>
#include <iostream>
#include <new>

using namespace bodyfit_cli;

int main(int argc, char *argv[])
{
    std::ios::sync_with_stdio(true);
    try
    {
        const Command command = parseCommandLine(argc, argv);
        switch (command.kind)
        {
        case Command::help: std::cout << mainHelpText(); return exit_success;
        case Command::generate_help: std::cout << generateHelpText(); return exit_success;
        case Command::version: std::cout << versionText(); return exit_success;
        case Command::generate: break;
        }
        installInterruptHandlers();
        const int status = runGenerate(command.generate_options, std::cout, std::cerr);
        std::cout.flush();
        return status;
    }
    catch (const bodyfit::InputError &error)
    {
        std::cout.flush();
        std::cerr << "bodyfit: error: " << error.what() << "\n";
        return exit_bad_input;
    }
    catch (const Interrupted &interrupted)
    {
        std::cerr << "bodyfit: " << interrupted.what() << "; the files written so far are whole\n";
        return 128 + interrupted.signalNumber();
    }
    catch (const std::bad_alloc &)
    {
        std::cout.flush();
        std::cerr << "bodyfit: error: not enough memory (an allocation failed although the estimate fitted): "
                     "choose a larger --dx or free memory\n";
        return exit_bad_input;
    }
    catch (const std::exception &error)
    {
        std::cerr << "bodyfit: internal error: " << error.what() << "\n";
        return exit_internal_error;
    }
    catch (...)
    {
        std::cerr << "bodyfit: internal error: an unknown exception\n";
        return exit_internal_error;
    }
}
