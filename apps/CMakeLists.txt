# apps/ targets
