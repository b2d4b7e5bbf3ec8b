// Builds the page the data asks for; `ready` tells a waiting test (or script) it is done.
window.dcReport.kind = DC.data.kind;
if (DC.data.kind === "flight") DC.flightPage(DC.data);
else if (DC.data.kind === "campaign") DC.campaignPage(DC.data);
else throw new Error("unknown report kind " + DC.data.kind);
window.dcReport.ready = true;
