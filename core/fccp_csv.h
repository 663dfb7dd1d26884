// The fast C++ CSV parser (Debian's libfccp-dev), included the one way every
// reader of CSV files here includes it; link the lblcheck_fccp target.
// fccp's error types copy names with strncpy into fixed buffers (truncation
// is intended there); GCC flags that where it inlines them into a caller.
#pragma once

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#pragma GCC diagnostic ignored "-Wrestrict"
#include <libfccp/csv.h>
#pragma GCC diagnostic pop
