"""Data package: the variant files of every task (shipped as ``dynagrade.variants``)."""
