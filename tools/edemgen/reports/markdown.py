"""Markdown tables of the paper reports."""


def row(*cells):
    return "| " + " | ".join(str(c) for c in cells) + " |"


def header_row(*cells):
    return [row(*cells), row(*["---"] * len(cells))]
