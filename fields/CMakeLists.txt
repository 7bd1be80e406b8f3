# fields/ targets
