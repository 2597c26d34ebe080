// libsystemc's own entry point refers to sc_main. erp's programs enter through main() and
// elaborate their simulations themselves (tlm/simulation.cpp), so this is never called; it is
// compiled into every executable that links erp_tlm.
extern "C" int sc_main(int, char*[]) { return 1; }
