// SPDX-License-Identifier: MIT
// dactyl check --confusable: called by RunCheck.
#ifndef DACTYL_APPS_DACTYL_CONFUSABLE_H_
#define DACTYL_APPS_DACTYL_CONFUSABLE_H_

#include <string>

#include "command.h"

namespace dactyl::cli {

int RunConfusable(const Args& args, const std::string& dir, const std::string& data);

}  // namespace dactyl::cli

#endif  // DACTYL_APPS_DACTYL_CONFUSABLE_H_
