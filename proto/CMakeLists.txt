# Generated C++ for the wire contracts: one library per proto package.
