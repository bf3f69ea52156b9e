"""The experiment layer: predamage training, damage, recovery by control, shape or both, the size effect, and a
campaign runner that does a whole design from a preset (see mjshift.campaign.runner for the directory layout)."""

from mjshift.records.champion import (
    CHAMPION_NAME,
    Champion,
    ChampionError,
    load_champion,
    save_champion,
)
from mjshift.evolve.genome import genome_from_json, genome_to_json
from mjshift.records.curves import CURVE_COLUMNS
from mjshift.records.layout import INTACT
from mjshift.campaign.design import Cost, RunSpec, cost_table, design, estimate
from mjshift.campaign.evaluation import BodyFitness
from mjshift.campaign.presets import DEMO, OPTIONS, PAPER, PRESETS, QUICK, SMOKE, STUDY, CampaignPreset, preset
from mjshift.campaign.recovery import pretrain, recover, size_effect
from mjshift.campaign.runner import (
    CampaignDiverged,
    CampaignError,
    CampaignSummary,
    comparison_table,
    run_campaign,
)
from mjshift.campaign.transfer import transfer_campaign
from mjshift.records.layout import CAMPAIGN_FILE, CURVES_FILE, TRANSFER_FILE
from mjshift.records.transfer_table import TransferError, TransferTable, read_transfer

__all__ = [
    "CAMPAIGN_FILE",
    "CHAMPION_NAME",
    "CURVES_FILE",
    "CURVE_COLUMNS",
    "DEMO",
    "INTACT",
    "OPTIONS",
    "PAPER",
    "PRESETS",
    "QUICK",
    "STUDY",
    "SMOKE",
    "TRANSFER_FILE",
    "BodyFitness",
    "CampaignDiverged",
    "CampaignError",
    "CampaignPreset",
    "CampaignSummary",
    "Champion",
    "ChampionError",
    "Cost",
    "RunSpec",
    "TransferError",
    "TransferTable",
    "comparison_table",
    "cost_table",
    "design",
    "estimate",
    "genome_from_json",
    "genome_to_json",
    "load_champion",
    "pretrain",
    "preset",
    "read_transfer",
    "recover",
    "run_campaign",
    "save_champion",
    "size_effect",
    "transfer_campaign",
]
