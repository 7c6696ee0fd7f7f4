# widgets library: see ui/widgets
