# A device that exits at once, without answering.
