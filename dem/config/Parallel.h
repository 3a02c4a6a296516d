#pragma once
// Loops shorter than this run serially: an OpenMP fork/join costs more than they do.
namespace ballast::dem {
inline constexpr long kMinParallelLoop = 1024;
}
