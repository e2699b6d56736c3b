#pragma once
// Schema 10 (issue 22, docs/multisite.md): the tables and columns of a multi-site study.

#include "core/storage/StudioSchema.h"

namespace sare::storage {

SchemaMigration multiSiteMigration();

} // namespace sare::storage
