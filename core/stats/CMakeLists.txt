# sources of core/stats are added here
