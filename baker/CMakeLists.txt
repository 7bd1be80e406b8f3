# baker/ targets
