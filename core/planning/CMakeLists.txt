# sources of core/planning are added here
