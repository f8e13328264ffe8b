"""Data package: the sheet and key templates (shipped as ``dynagrade.templates``)."""
