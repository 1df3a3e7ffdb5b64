// orbita: the executable. All of the command line lives in cli_main (src/app/cli.cpp).
#include "orbita/app/cli.hpp"

int main(int argc, char** argv) {
  return orbita::app::cli_main(argc, argv);
}
