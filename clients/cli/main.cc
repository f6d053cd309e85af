#include "clients/cli/app.h"

int main(int argc, char** argv) { return trajbench::cli::RunApp(argc, argv); }
