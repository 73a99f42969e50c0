// A format module from "another build": it exports the entry point io looks for, with an ABI number no build of
// hsig uses (0), so that the test Formats.ModulesLoadOnDemandAndRefuseOtherBuilds sees it refused.
extern "C" __attribute__((visibility("default"))) const void* hsig_io_graph_module() {
  static const int abi = 0;
  return &abi;
}
