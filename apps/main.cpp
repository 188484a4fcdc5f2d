// The salto executable: everything but main() is the library salto_app (apps/app.hpp).
#include "app.hpp"

int main(int argc, char** argv) { return salto::cli::RunApp(argc, argv); }
