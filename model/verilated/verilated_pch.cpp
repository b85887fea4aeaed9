// The translation unit that brdf_verilated_pch needs in order to build
// Verilator's precompiled headers (model/verilated/CMakeLists.txt).
