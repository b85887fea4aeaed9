# The SystemC model of the block.
