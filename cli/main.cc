#include "cli/cli_context.h"

int main(int argc, char** argv) { return bboe::runCli(argc, argv); }
