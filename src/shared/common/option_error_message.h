#pragma once

#include <boost/program_options/errors.hpp>

#include <string>

namespace bodyfit
{
// The message of a Boost.Program_options error, safe for any command line.
// Boost 1.74 fills its %placeholders% by replacing each one until none is left, which never ends
// when the user's own token holds the placeholder (e.g. "--x%original_token%"). This fills the
// template once, left to right, so what the user typed is quoted, never expanded.
std::string optionErrorMessage(const boost::program_options::error &error);
} // namespace bodyfit
