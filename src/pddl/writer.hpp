#pragma once

#include <string>

#include "pddl/model.hpp"

namespace mba::pddl {

// PDDL text for a model, in a canonical layout: parsing it gives back an
// equal model. Numbers are printed so that they read back exactly.
std::string write_domain(const Domain& domain);
std::string write_problem(const Problem& problem);

// Pieces, for messages and generated problems.
std::string write_atom(const Atom& atom);
std::string write_expression(const Expression& expression);
std::string write_condition(const Condition& condition);
std::string write_number(double value);

}  // namespace mba::pddl
