#include "../lib/ptest.h"
int main(void) { return pt_done(); }
